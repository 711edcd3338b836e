"""``pvenvmap chart``: error against frame time for every method.

For each scene in :data:`pvenvmap.tools.scenes.CHART_SCENES`, each method and each
face size, :func:`pvenvmap.tools.measure.measure` times update frames
(``update="always"``, so every frame recaptures: the cost of a live
reflection) and measures the error against the ray-traced true mirror.  The
default's interactive frames (a mouse drag: :mod:`pvenvmap.interaction`) are points of
their own, ``auto (interactive)``, on the same axes.  The roughness axis repeats it with the
reflectors a white PBR metal of roughness 0.2 and 0.5,
against the glossy truth (:mod:`pvenvmap.truth.glossy`), in panels of their own.  The
result is a PNG with one panel per scene and the Pareto front marked, a CSV
and a JSON of every point, and the angular-error table of the targets.
"""

from __future__ import annotations

import csv
import json
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .. import methods as method_registry
from . import measure
from .scenes import CHART_SCENES, add_chart_scene

METHODS = (*method_registry.METHODS, "auto")
"""Every method, and ``auto``; a method for flat reflectors only is drawn on flat scenes only."""

FLAT_SCENES = ("floor",)

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


FULL_SIZES = (32, 64, 128, 256, 512, 1024)
QUICK_SIZES = (32, 128)

ROUGHNESSES = (0.2, 0.5)
"""The roughness axis: besides the mirrors, every method on a white PBR metal of these
roughnesses, against the glossy truth, on :data:`ROUGH_SCENES` at :data:`ROUGH_SIZES`."""
ROUGH_SCENES = ("far", "near", "floor")
ROUGH_SIZES = (32, 128)


def panel(scene: str, roughness: float) -> str:
    """A point's panel: its scene, and its roughness where it has one."""
    return scene if roughness <= 0.0 else f"{scene}, roughness {roughness:g}"


def pareto_front(points: ArrayLike) -> list[int]:
    """Indices of points no other point beats in both time and error.

    Parameters
    ----------
    points : list of (time, error)
    """
    front = []
    for i, (t, e) in enumerate(points):
        dominated = any(
            (t2 <= t and e2 <= e) and (t2 < t or e2 < e)
            for j, (t2, e2) in enumerate(points)
            if j != i
        )
        if not dominated:
            front.append(i)
    return front


def run(
    *,
    sizes=FULL_SIZES,
    scenes=CHART_SCENES,
    methods=METHODS,
    window: int | None = None,
    frames: int = 7,
    roughnesses=ROUGHNESSES,
    rough_scenes=ROUGH_SCENES,
    rough_sizes=ROUGH_SIZES,
    interactive: bool = True,
):
    """Measure every point: the mirrors, the default's interactive frames (``"auto
    (interactive)"``: what a mouse drag draws, :func:`pvenvmap.tools.measure.measure`),
    then the roughness axis.

    Returns
    -------
    list of Measurement
        A rough point's ``scene`` is its panel (:func:`panel`).
    """
    window = window or max(sizes)
    jobs = [
        (scene, method, size, 0.0, False)
        for scene in scenes
        for method in methods
        if _applies(method, scene)
        for size in sizes
    ]
    if interactive and "auto" in methods:
        jobs += [(scene, "auto", size, 0.0, True) for scene in scenes for size in sizes]
    jobs += [
        (scene, method, size, roughness, False)
        for roughness in roughnesses
        for scene in rough_scenes
        for method in methods
        if _applies(method, scene)
        for size in rough_sizes
    ]
    from tqdm import tqdm

    progress = tqdm(total=len(jobs), unit="point", file=sys.stderr)
    out = []
    for scene, method, size, roughness, dragged in jobs:
        out.append(
            measure.measure(
                lambda pl, opts, scene=scene, r=roughness: add_chart_scene(
                    pl, scene, opts, roughness=r
                ),
                scene=panel(scene, roughness),
                method=method,
                resolution=size,
                window=window,
                frames=frames,
                roughness=roughness,
                interactive=dragged,
            )
        )
        progress.set_postfix_str(f"{panel(scene, roughness)} {method} {size}px")
        progress.update()
    progress.close()
    return out


def _applies(method: str, scene: str) -> bool:
    if method == "auto":
        return True
    return scene in FLAT_SCENES or not method_registry.get(method).flat_only


def angular_table(
    *, methods=method_registry.ENVIRONMENT_METHODS, resolution=256, window: int = 400
) -> dict:
    """Per-band angular error of every environment-map method in the direction-encoded sky
    (the mirror sphere at the sky's centre, where an environment map is exact)."""
    return {
        m: measure.angular_errors(method=m, resolution=resolution, window=window) for m in methods
    }


def _xy(p):
    return p.frame_ms, p.mean_error_centroid


def _xy_true(p):
    return p.frame_ms, p.mean_error


def plot(points: ArrayLike, path: str | Path) -> None:
    """Error against frame time, one panel per scene, Pareto front marked.

    x: milliseconds of a frame with a live update (``update="always"``);
    the dash-dotted line is the same scene's plain frame (no reflection,
    timed interleaved with it).  Not the difference of the two: a perfect
    mirror skips the surface's lighting, so where its update is cheap the
    reflective frame costs less than the plain one.  y: mean colour error
    against what an ideal environment map shows (the method's own error);
    the dotted line is the best error against the true mirror, the floor no
    environment map gets under.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scenes = list(dict.fromkeys(p.scene for p in points))
    methods = list(dict.fromkeys(p.method for p in points))
    markers = dict(zip(methods, "osD^v<>Px", strict=False))
    rows = (
        (_xy, "mean colour error vs ideal environment map"),
        (_xy_true, "mean colour error vs true mirror"),
    )
    fig, axes = plt.subplots(
        len(rows), len(scenes), figsize=(4.4 * len(scenes), 4.0 * len(rows)), squeeze=False
    )
    for row, (xy, label) in zip(axes, rows, strict=True):
        for ax, scene in zip(row, scenes, strict=True):
            mine = [p for p in points if p.scene == scene]
            for method in methods:
                pts = sorted((p for p in mine if p.method == method), key=lambda p: p.resolution)
                if not pts:
                    continue
                xs, ys = zip(*(xy(p) for p in pts), strict=True)
                style = {"color": "k", "lw": 2.0} if method == "auto" else {}
                if method.endswith("(interactive)"):
                    style = {"color": "k", "lw": 1.0, "ls": ":"}
                ax.plot(xs, ys, marker=markers[method], label=method, **style)
                for p, x, y in zip(pts, xs, ys, strict=True):
                    ax.annotate(str(p.resolution), (x, y), fontsize=6)
            front = sorted((mine[i] for i in pareto_front([xy(p) for p in mine])), key=xy)
            fx, fy = zip(*(xy(p) for p in front), strict=True)
            ax.plot(fx, fy, "k--", lw=1, label="Pareto front")
            ax.scatter(fx, fy, s=90, facecolors="none", edgecolors="k")
            if xy is _xy:
                floor = min(p.mean_error for p in mine)
                ax.axhline(floor, color="gray", lw=0.8, ls=":", label="best vs true mirror")
            plain = float(np.median([p.plain_ms for p in mine]))
            ax.axvline(plain, color="gray", lw=0.8, ls="-.", label="plain frame")
            ax.set_yscale("log")  # frame times span well under a decade: x stays linear
            ax.set_title(scene)
            ax.set_xlabel("ms per frame with a live update")
            ax.set_ylabel(label)
            ax.grid(True, which="both", alpha=0.3)
    handles = {}
    for ax in axes.ravel():
        for handle, name in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(name, handle)
    fig.legend(handles.values(), handles.keys(), loc="upper right", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write(points: ArrayLike, angular: ArrayLike, output_dir) -> dict:
    """Write chart.png, chart.csv and chart.json; return the file paths."""
    output = Path(output_dir)
    output.mkdir(parents=True, exist_ok=True)
    rows = [{**p.as_dict(), "added_ms": p.added_ms} for p in points]
    with open(output / "chart.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    front, front_true = {}, {}
    for scene in dict.fromkeys(p.scene for p in points):
        mine = [p for p in points if p.scene == scene]
        front[scene] = [
            (mine[i].method, mine[i].resolution) for i in pareto_front([_xy(p) for p in mine])
        ]
        front_true[scene] = [
            (mine[i].method, mine[i].resolution) for i in pareto_front([_xy_true(p) for p in mine])
        ]

    def clean(value):
        if isinstance(value, float) and not math.isfinite(value):
            return None
        if isinstance(value, dict):
            return {k: clean(v) for k, v in value.items()}
        if isinstance(value, list | tuple):
            return [clean(v) for v in value]
        return value

    with open(output / "chart.json", "w") as f:
        json.dump(
            clean(
                {
                    "points": rows,
                    "pareto_front": front,
                    "pareto_front_true_mirror": front_true,
                    "angular": angular,
                }
            ),
            f,
            indent=1,
        )
    plot(points, output / "chart.png")
    return {name: str(output / name) for name in ("chart.png", "chart.csv", "chart.json")}


def load(path: str | Path) -> tuple[list, dict]:
    """Points and angular table from a ``chart.json`` written before."""
    data = json.loads(Path(path).read_text())
    fields = set(measure.Measurement.__dataclass_fields__)
    points = [
        measure.Measurement(
            **{k: (float("nan") if v is None else v) for k, v in p.items() if k in fields}
        )
        for p in data["points"]
    ]
    return points, data.get("angular", {})


def main(*, quick: bool, output_dir: str, replot: str | None = None) -> int:
    """Run the chart (``--quick``: two sizes, two scenes, a 200-px window).

    ``replot``: redraw from a saved ``chart.json`` instead of measuring.
    """
    if replot:
        points, angular = load(replot)
    elif quick:
        points = run(
            sizes=QUICK_SIZES,
            scenes=("far", "near", "floor"),
            window=200,
            frames=2,
            roughnesses=(0.5,),
            rough_scenes=("near",),
            rough_sizes=(32,),
        )
        angular = angular_table(resolution=128, window=200)
    else:
        points = run()
        angular = angular_table()
    files = write(points, angular, output_dir)
    for _name, path in files.items():
        print(f"wrote {path}")
    return 0

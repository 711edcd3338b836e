"""``pvenvmap bench``: what a live reflection costs, as ratios measured in one run.

Every variant renders the same scene in its own plotter; the timed frames
are interleaved (plain, live update, idle, six bare faces, CPU readback, ...)
so that drift in the machine's speed hits all of them alike.  Reported:

- ``update_over_six_faces``: (live update frame - plain frame) / six bare
  face renders of the same size.  1.0 is the floor: a live reflection cannot
  cost less than its faces.
- ``update_from_idle_over_six_faces``: (live update frame - idle frame) /
  six bare faces: what updating adds to a frame that shows the same
  reflection without updating it (stricter where a mirror is cheaper to draw
  than the plain surface, as a pure mirror, whose lighting is skipped, is).
- ``idle_over_plain``: a frame where nothing changed, over a plain frame.
- ``readback_over_gpu``: added cost of the CPU-readback pipeline over the
  GPU pipeline's.
- ``reflectors_2_over_1``, ``reflectors_4_over_1``: added cost of N live
  reflectors (over a plain frame with the same N spheres) over one's.
- ``heavy_over_light``: six-face capture of a 5M- over a 50k-triangle
  environment at 128 px (with proxies), and ``proxy_psnr_loss_db``.
- ``import_seconds``, ``first_frame_ratio``: cold start.
- ``default_still_over_plain``, ``default_drag_over_plain``,
  ``default_orbit_over_spheremap``: the default on the frames users draw
  (:mod:`pvenvmap.tools.frame_kinds`); ``default_16_first_frame_over_spheremap`` and
  ``default_16_drag_over_plain``: sixteen of them (:mod:`pvenvmap.tools.many_reflectors`,
  not in the quick run).
"""

from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..diagnostics import quiet_accuracy_warnings
from . import many_reflectors
from .frame_kinds import default_ratios
from .glossy_bench import glossy_ratios
from .measure import frame_seconds, in_fresh_process, in_turn, new_plotter

if TYPE_CHECKING:
    import pyvista as pv


def environment(pl: pv.Plotter, *, triangles: int = 250_000, seed: int = 0) -> None:
    """Lit, coloured objects around the origin with about ``triangles`` triangles."""
    import pyvista as pv

    rng = np.random.default_rng(seed)
    pl.add_mesh(pv.Plane(center=(0, 0, -1.5), i_size=30, j_size=30), color="#d0d0c8")
    count = 8
    res = max(int(math.sqrt(triangles / count / 2)), 8)
    for i in range(count):
        angle = 2 * math.pi * i / count
        center = (5 * math.cos(angle), 5 * math.sin(angle), rng.uniform(-0.5, 1.0))
        pl.add_mesh(
            pv.Sphere(radius=1.0, center=center, theta_resolution=res, phi_resolution=res),
            color=rng.uniform(0.2, 1.0, 3),
        )
    pl.camera_position = [(7.0, -6.0, 3.5), (0, 0, 0), (0, 0, 1)]


def _reflector(pl, options, *, center=(0.0, 0.0, 0.0)):
    import pyvista as pv

    mesh = pv.Sphere(radius=1.2, center=center, theta_resolution=64, phi_resolution=64)
    if options is None:
        return pl.add_mesh(mesh, smooth_shading=True)
    return pl.add_mesh(mesh, dynamic_reflection=options)


def _six_bare_faces(pl: pv.Plotter) -> float:
    """Six face renders into their atlas slots: no remap, no checks, no bookkeeping."""
    from ..render.framebuffers import saved_framebuffers, virtual_window

    capture = next(iter(pl.reflections)).method.capture
    window = pl.render_window
    window.MakeCurrent()
    start = time.perf_counter()
    with saved_framebuffers(window), virtual_window(window, *capture.atlas.size):
        capture.atlas.bind_for_drawing()
        for ren in capture.renderers:  # viewports and cameras as the last capture left them
            ren.Render()
    window.WaitForCompletion()
    return time.perf_counter() - start


@quiet_accuracy_warnings()
def frame_ratios(
    *, window=(640, 480), face: int = 256, triangles: int = 250_000, repeats: int = 30
) -> dict:
    """The frame-cost ratios, interleaved."""
    from .readback import register

    register()
    # The seed's method: these ratios have been tracked since it was the only one.
    live = {"update": "always", "resolution": face, "method": "spheremap"}
    variants = {
        "plain": (None, 1),
        "live": (live, 1),
        "idle": ({"update": "auto", "resolution": face, "method": "spheremap"}, 1),
        "readback": ({**live, "method": "readback"}, 1),
        "live_x2": (live, 2),
        "live_x4": (live, 4),
        # the same N spheres, not reflecting: what N reflectors add is measured
        # against these, so that drawing N spheres is not counted as overhead
        "plain_x2": (None, 2),
        "plain_x4": (None, 4),
    }
    plotters = {}
    for name, (options, count) in variants.items():
        pl = new_plotter(1)
        pl.window_size = list(window)
        environment(pl, triangles=triangles)
        for k in range(count):
            # Stacked up the ring's axis, each reflector sees the same ring of
            # objects, so a superlinear cost would be overhead, not scene.
            offset = (0.0, 0.0, 2.6 * k)
            _reflector(pl, options, center=offset)
        pl.screenshot()
        plotters[name] = pl
    # Each turn renders one plotter twice.  The first frame follows another
    # heavy plotter's, which on llvmpipe makes a live update dearer
    # (docs/performance.md; a tiny plotter in between does not: likely
    # evicted CPU caches); the
    # second follows its own, as in an app that redraws one window.  The
    # ratios use the second ("warm"); the first ("cold") are reported too.
    warm = {name: [] for name in [*variants, "six_faces"]}
    cold = {name: [] for name in [*variants, "six_faces"]}
    from tqdm import tqdm

    try:
        for _ in tqdm(range(repeats), desc="frame ratios", unit="round", file=sys.stderr):
            cold["six_faces"].append(_six_bare_faces(plotters["live"]))
            for name, pl in plotters.items():
                cold[name].append(frame_seconds(pl))
                warm[name].append(frame_seconds(pl))
                if name == "live":
                    warm["six_faces"].append(_six_bare_faces(pl))
    finally:
        for pl in plotters.values():
            pl.close()
    return {
        "window": list(window),
        "face": face,
        "triangles": triangles,
        "repeats": repeats,
        "ms": _medians_ms(warm),
        **_frame_ratio_values(warm),
        "cold": {"ms": _medians_ms(cold), **_frame_ratio_values(cold)},
    }


def _medians_ms(samples: dict) -> dict:
    return {name: 1000 * float(np.median(v)) for name, v in samples.items()}


def _frame_ratio_values(samples: dict) -> dict:
    # Ratios within each round of the interleaved loop, then the median:
    # drift in the machine's speed cancels within a round.  "ci95" is a
    # bootstrap 95% interval of each median, to tell findings from noise.
    t = {name: np.asarray(v) for name, v in samples.items()}
    added = t["live"] - t["plain"]
    per_round = {
        "update_over_six_faces": added / t["six_faces"],
        "update_from_idle_over_six_faces": (t["live"] - t["idle"]) / t["six_faces"],
        "idle_over_plain": t["idle"] / t["plain"],
        "readback_over_gpu": (t["readback"] - t["plain"]) / added,
        "reflectors_2_over_1": (t["live_x2"] - t["plain_x2"]) / added,
        "reflectors_4_over_1": (t["live_x4"] - t["plain_x4"]) / added,
    }
    rng = np.random.default_rng(0)
    out: dict = {name: float(np.median(v)) for name, v in per_round.items()}
    out["ci95"] = {}
    for name, v in per_round.items():
        resampled = np.median(rng.choice(v, size=(2000, len(v))), axis=1)
        out["ci95"][name] = [float(q) for q in np.percentile(resampled, [2.5, 97.5])]
    return out


@quiet_accuracy_warnings()
def method_ratios(
    *, window=(640, 480), face: int = 256, triangles: int = 250_000, repeats: int = 15
) -> dict:
    """What the true-mirror methods cost beside what they replace, interleaved.

    - ``localized_update_over_cubemap``: what an update adds to a frame
      (the capture and its layers, the search) for the distance-corrected cube map, over the
      same for the plain cube map;
    - ``localized_idle_over_cubemap_idle``: a frame with no update: the
      search along each fragment's ray against the plain lookup;
    - ``planar_update_over_one_render``: a planar mirror's live update (a
      floor under the same scene) over one bare render of the scene from its
      mirrored camera at its size.
    """
    import pyvista as pv

    def plotter(options, *, floor: bool):
        pl = new_plotter(1)
        pl.window_size = list(window)
        environment(pl, triangles=triangles)
        mesh = pv.Plane(center=(0, 0, -1.3), i_size=12, j_size=12)
        if floor:
            if options is None:
                pl.add_mesh(mesh)
            else:
                pl.add_mesh(mesh, dynamic_reflection=options)
        else:
            _reflector(pl, options)
        pl.screenshot()
        return pl

    always = {"update": "always", "resolution": face}
    plotters = {
        "plain": plotter(None, floor=False),
        "cubemap": plotter({**always, "method": "cubemap"}, floor=False),
        "localized": plotter({**always, "method": "localized"}, floor=False),
        "cubemap_idle": plotter({"method": "cubemap", "resolution": face}, floor=False),
        "localized_idle": plotter({"method": "localized", "resolution": face}, floor=False),
        "plain_floor": plotter(None, floor=True),
        "planar": plotter({"update": "always", "method": "planar"}, floor=True),
    }
    times = {name: [] for name in [*plotters, "mirror_render"]}
    from tqdm import tqdm

    try:
        for _ in tqdm(range(repeats), desc="method ratios", unit="round", file=sys.stderr):
            for name, pl in plotters.items():
                frame_seconds(pl)
                times[name].append(frame_seconds(pl))
            times["mirror_render"].append(_bare_mirror_render(plotters["planar"]))
    finally:
        for pl in plotters.values():
            pl.close()
    t = {name: np.asarray(v) for name, v in times.items()}
    per_round = {
        "localized_update_over_cubemap": (t["localized"] - t["localized_idle"])
        / (t["cubemap"] - t["cubemap_idle"]),
        "localized_idle_over_cubemap_idle": t["localized_idle"] / t["cubemap_idle"],
        "planar_update_over_one_render": (t["planar"] - t["plain_floor"]) / t["mirror_render"],
    }
    return {
        "ms": _medians_ms(times),
        **{name: float(np.median(v)) for name, v in per_round.items()},
    }


def _bare_mirror_render(pl: pv.Plotter) -> float:
    """The planar mirror's own render of the scene, alone, as its last update left it."""
    from ..render.framebuffers import saved_framebuffers, virtual_window

    method = next(iter(pl.reflections)).method
    window = pl.render_window
    window.MakeCurrent()
    size = method.target.size
    start = time.perf_counter()
    with saved_framebuffers(window), virtual_window(window, *size):
        method.target.bind_for_drawing()
        method.view_renderer.Render()
    window.WaitForCompletion()
    return time.perf_counter() - start


@quiet_accuracy_warnings()
def proxy_ratios(
    *, face: int = 128, heavy: int = 5_000_000, light: int = 50_000, repeats: int = 5
) -> dict:
    """Six-face capture of a heavy over a light environment, and what proxies cost in PSNR.

    The environment is unlit so that the ray-traced truth applies; the PSNR
    loss is the reflection's PSNR against the truth at full detail minus
    the same with proxies.
    """
    import pyvista as pv

    from .measure import error_against_truth

    def build(triangles: int, decimate: bool):
        pl = new_plotter(256)
        res = max(int(math.sqrt(triangles / 2)), 8)
        pl.add_mesh(
            pv.Plane(center=(0, 0, -1.5), i_size=30, j_size=30), color="#d0d0c8", lighting=False
        )
        ball = pv.Sphere(radius=2.0, center=(5, 0, 0.5), theta_resolution=res, phi_resolution=res)
        ball.cell_data["band"] = (
            np.arange(ball.n_cells) // (2 * res)
        ) % 2  # stripes that show detail
        pl.add_mesh(
            ball, scalars="band", cmap=["tomato", "navy"], lighting=False, show_scalar_bar=False
        )
        # the seed's method, as this ratio has always been measured
        options = {
            "resolution": face,
            "decimate": decimate,
            "update": "always",
            "method": "spheremap",
        }
        pl.add_mesh(
            pv.Sphere(radius=1.0, theta_resolution=96, phi_resolution=96),
            dynamic_reflection=options,
        )
        pl.camera_position = [(1.5, -4, 1), (0, 0, 0), (0, 0, 1)]
        pl.screenshot()
        return pl

    plotters = {
        "heavy": build(heavy, True),
        "light": build(light, True),
        "heavy_full": build(heavy, False),
    }
    try:
        times = {name: [] for name in plotters}
        from tqdm import tqdm

        for _ in tqdm(range(repeats), desc="proxy ratios", unit="round", file=sys.stderr):
            for name, pl in plotters.items():
                times[name].append(_six_bare_faces(pl))
        psnr = {}
        for name in ("heavy", "heavy_full"):
            pl = plotters[name]
            pl.render()
            summary, _ = error_against_truth(pl.screenshot() / 255.0, pl, mode="centroid")
            psnr[name] = summary["psnr"]
        proxy_triangles = sum(
            p.GetMapper().GetInput().GetNumberOfCells()
            for p in next(iter(plotters["heavy"].reflections)).drawn_props
        )
    finally:
        for pl in plotters.values():
            pl.close()
    ms = {k: 1000 * float(np.median(v)) for k, v in times.items()}
    return {
        "ms": ms,
        "heavy_over_light": ms["heavy"] / ms["light"],
        "heavy_full_over_light": ms["heavy_full"] / ms["light"],
        "psnr_full_db": psnr["heavy_full"],
        "psnr_proxy_db": psnr["heavy"],
        "proxy_psnr_loss_db": psnr["heavy_full"] - psnr["heavy"],
        "proxy_triangles": proxy_triangles,
    }


def cold_start(*, repeats: int = 5) -> dict:
    """Import time added by pvenvmap, and first reflective over first plain frame."""

    def run(code: str) -> float:
        return float(in_fresh_process(code))

    # The baseline imports pyvista.plotting too: pvenvmap must (to register
    # its component and extend add_mesh), and every plotting script does.
    imp = (
        "import time; t = time.perf_counter(); import pyvista, pyvista.plotting{};"
        "print(time.perf_counter() - t)"
    )
    first = (
        "import time, pyvista as pv, pvenvmap;"
        "pl = pv.Plotter(off_screen=True, window_size=(640, 480));"
        "pl.add_mesh(pv.Cube(center=(3, 0, 0)), color='red');"
        "pl.add_mesh(pv.Sphere(){}); t = time.perf_counter(); pl.screenshot();"
        "print(time.perf_counter() - t)"
    )
    samples = {"pyvista": [], "pvenvmap": [], "plain": [], "reflective": []}
    from tqdm import tqdm

    for _ in tqdm(range(repeats), desc="cold starts", unit="round", file=sys.stderr):
        samples["pyvista"].append(run(imp.format("")))
        samples["pvenvmap"].append(run(imp.format(", pvenvmap")))
        variants = (("plain", ""), ("reflective", ", dynamic_reflection=True"))
        for name, option in in_turn(variants, len(samples["plain"])):
            samples[name].append(run(first.format(option)))
    med = {k: float(np.median(v)) for k, v in samples.items()}
    t = {k: np.asarray(v) for k, v in samples.items()}
    # paired within each repeat, like the frame ratios: drift cancels
    return {
        "seconds": med,
        "import_seconds": float(np.median(t["pvenvmap"] - t["pyvista"])),
        "first_frame_ratio": float(np.median(t["reflective"] / t["plain"])),
    }


TARGETS = {
    "update_over_six_faces": 1.1,
    "localized_update_over_cubemap": 1.3,
    "planar_update_over_one_render": 1.2,
    "idle_over_plain": 1.05,
    "heavy_over_light": 2.0,
    "proxy_psnr_loss_db": 1.0,
    "import_seconds": 0.2,
    "first_frame_ratio": 1.5,
    "default_still_over_plain": 1.10,
    "default_drag_over_plain": 1.3,
    "default_orbit_over_spheremap": 1.5,
    "default_16_first_frame_over_spheremap": 2.0,
    "default_16_drag_over_plain": 2.0,
    "glossy_update_over_mirror": 1.3,
    "glossy_idle_over_mirror": 1.05,
}


def plot(results: dict, path: str | Path) -> None:
    """Bar chart of each ratio against its target."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = [n for n in TARGETS if n in results]
    values = [results[n] for n in names]
    fig, ax = plt.subplots(figsize=(7, 3.2))
    ax.bar(
        names,
        values,
        color=[
            "tab:green" if v <= TARGETS[n] else "tab:red"
            for n, v in zip(names, values, strict=True)
        ],
    )
    ax.scatter(names, [TARGETS[n] for n in names], marker="_", s=900, color="k", label="target")
    ax.set_ylabel("ratio (seconds for import)")
    ax.tick_params(axis="x", labelrotation=20, labelsize=7)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(*, quick: bool, output_dir: str, window=(640, 480)) -> int:
    """Run everything, print a table, write bench.json and bench.png."""
    if quick:
        frames = frame_ratios(window=window, face=64, triangles=20_000, repeats=4)
        mirrors = method_ratios(window=window, face=64, triangles=20_000, repeats=3)
        proxies = proxy_ratios(face=64, heavy=400_000, light=20_000, repeats=3)
        start = cold_start(repeats=1)
        defaults = default_ratios(window=(320, 240), rounds=3)
        glossy = glossy_ratios(window=(320, 240), rounds=3)
    else:
        frames = frame_ratios(window=window)
        mirrors = method_ratios(window=window)
        proxies = proxy_ratios()
        start = cold_start(repeats=15)
        defaults = {**default_ratios(), **many_reflectors.ratios()}
        glossy = glossy_ratios(window=window)
    results = {
        **frames,
        **{k: v for k, v in mirrors.items() if k != "ms"},
        **{k: v for k, v in proxies.items() if k != "ms"},
        **start,
        **defaults,
        **glossy,
    }
    results["proxy_ms"] = proxies["ms"]
    results["method_ms"] = mirrors["ms"]
    out = Path(output_dir)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "bench.json", "w") as f:
        json.dump(results, f, indent=1)
    plot(results, out / "bench.png")
    print(f"{'measure':<24}{'value':>10}{'target':>10}{'cold':>10}")
    for name in (
        "update_over_six_faces",
        "update_from_idle_over_six_faces",
        "idle_over_plain",
        "readback_over_gpu",
        "reflectors_2_over_1",
        "reflectors_4_over_1",
        "localized_update_over_cubemap",
        "localized_idle_over_cubemap_idle",
        "planar_update_over_one_render",
        "heavy_over_light",
        "heavy_full_over_light",
        "proxy_psnr_loss_db",
        "import_seconds",
        "first_frame_ratio",
        "default_still_over_plain",
        "default_drag_over_plain",
        "default_orbit_over_spheremap",
        "glossy_update_over_mirror",
        "glossy_idle_over_mirror",
    ):
        target = TARGETS.get(name)
        after_other = results["cold"].get(name)
        interval = results["ci95"].get(name)
        print(
            f"{name:<24}{results[name]:>10.3f}{'' if target is None else f'<= {target}':>10}"
            f"{'' if after_other is None else f'{after_other:.3f}':>10}"
            f"{'' if interval is None else f'  95% CI {interval[0]:.2f}-{interval[1]:.2f}'}"
        )
    print("cold: the frame right after another plotter's (see frame_ratios)")
    print("frame ms:", {k: round(v, 2) for k, v in frames["ms"].items()})
    print(f"wrote {out / 'bench.json'} and {out / 'bench.png'}")
    return 0

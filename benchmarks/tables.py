"""Markdown tables for the docs from saved chart.json / bench.json.

python benchmarks/tables.py chart  docs/data/chart.json
python benchmarks/tables.py angular docs/data/chart.json
python benchmarks/tables.py bench  docs/data/bench.json
python benchmarks/tables.py true_mirror docs/data/chart_true_mirror.json
"""

from __future__ import annotations

import itertools
import json
import sys
from pathlib import Path
from statistics import median


def _by_key(points) -> dict:
    """Chart points by ``(scene, method, resolution)``."""
    return {(p["scene"], p["method"], p["resolution"]): p for p in points}


def chart_table(data) -> str:
    points = data["points"]
    by_key = _by_key(points)
    scenes = list(dict.fromkeys(p["scene"] for p in points))
    methods = list(dict.fromkeys(p["method"] for p in points))
    lines = [
        "Per scene and method at 256-px and 1024-px faces: ms per frame with a live update, PSNR "
        "(dB) against the ideal environment map, and wrong pixels against the true mirror.  "
        "Plain frame (no reflection), median ms: "
        + ", ".join(
            f"{scene} {median([p['plain_ms'] for p in points if p['scene'] == scene]):.0f}"
            for scene in scenes
        )
        + ".",
        "",
        "| scene | method | 256 px: ms / PSNR / wrong | 1024 px: ms / PSNR / wrong |",
        "| --- | --- | --- | --- |",
    ]
    for scene in scenes:
        for method in methods:
            cells = []
            for size in (256, 1024):
                p = by_key.get((scene, method, size))
                cells.append(
                    "n/a"
                    if p is None
                    else f"{p['frame_ms']:.0f} / {p['psnr_centroid']:.1f} / "
                    f"{p['wrong_fraction']:.1%}"
                )
            lines.append(f"| {scene} | {method} | {cells[0]} | {cells[1]} |")
    front = data["pareto_front"]
    lines += [
        "",
        "Pareto front (method, face size): "
        + "; ".join(
            f"**{s}**: " + ", ".join(f"{m} {r}" for m, r in pts) for s, pts in front.items()
        ),
    ]
    far = [p for p in points if p["scene"] == "far"]
    best = max(far, key=lambda p: p["psnr_centroid"])
    lines += [
        "",
        f"Best on `far` against the centroid truth: {best['method']} at {best['resolution']} px, "
        f"{best['psnr_centroid']:.1f} dB (target >= 35 dB).",
    ]
    return "\n".join(lines)


def true_mirror_table(data) -> str:
    """docs/accuracy.md's true-mirror table: ms / PSNR and wrong pixels against the true
    mirror / PSNR against the ideal map, at each size the run has."""
    points = data["points"]
    by_key = _by_key(points)
    scenes = list(dict.fromkeys(p["scene"] for p in points))
    methods = list(dict.fromkeys(p["method"] for p in points))
    sizes = sorted({p["resolution"] for p in points})
    lines = [
        "| scene | method | " + " | ".join(f"{s} px" for s in sizes) + " |",
        "| --- | --- | " + " | ".join("---" for _ in sizes) + " |",
    ]
    for scene in scenes:
        for method in methods:
            cells = []
            for size in sizes:
                p = by_key.get((scene, method, size))
                cells.append(
                    "n/a"
                    if p is None
                    else f"{p['frame_ms']:.0f} / {p['psnr']:.1f} / "
                    f"{100 * p['wrong_fraction']:.1f}% / {p['psnr_centroid']:.1f}"
                )
            if any(c != "n/a" for c in cells):
                lines.append(f"| {scene} | {method} | " + " | ".join(cells) + " |")
    front = data.get("pareto_front_true_mirror", {})
    if front:
        lines.append("")
        lines.append(
            "Pareto front against the true mirror (method, size): "
            + "; ".join(
                f"**{scene}**: " + ", ".join(f"{m} {r}" for m, r in entries)
                for scene, entries in front.items()
            )
            + "."
        )
    return "\n".join(lines)


def angular_table(data) -> str:
    angular = data["angular"]
    edges = next(iter(angular.values()))["band_edges"]
    bands = [f"{int(a)}-{int(b)}" for a, b in itertools.pairwise(edges)]
    lines = [
        "Angular error (degrees) of the direction looked up, p95 / p99 per band of reflection "
        "angle; measurement floor (8-bit, two-pass code): "
        f"{next(iter(angular.values()))['quantization_p99']:.3f} p99.",
        "",
        "| method | " + " | ".join(bands) + " |",
        "| --- |" + " --- |" * len(bands),
    ]
    for method, v in angular.items():
        cells = [
            f"{a:.2f} / {b:.2f}"
            for a, b in zip(v["angular_p95_by_band"], v["angular_p99_by_band"], strict=True)
        ]
        lines.append(f"| {method} | " + " | ".join(cells) + " |")
    cube = angular.get("cubemap")
    sphere = angular.get("spheremap")
    lines.append("")
    if cube:
        worst = max(cube["angular_p99_by_band"])
        verdict = "met" if worst <= 0.45 else "not met"
        lines.append(f"- cube map p99 <= 0.45 deg in every band: worst {worst:.2f} deg: {verdict}.")
    if sphere:
        worst = max(sphere["angular_p95_by_band"][:5])
        verdict = "met" if worst <= 1 else "not met"
        lines.append(f"- sphere map p95 <= 1 deg up to 150 deg: worst {worst:.2f} deg: {verdict}.")
    return "\n".join(lines)


def bench_table(data) -> str:
    rows = [
        ("update_over_six_faces", "live update's added cost / six bare face renders", "<= 1.1"),
        (
            "update_from_idle_over_six_faces",
            "live update frame minus idle frame / six bare face renders",
            "",
        ),
        ("idle_over_plain", "frame where nothing changed / plain frame", "<= 1.05"),
        ("readback_over_gpu", "CPU-readback pipeline's added cost / GPU pipeline's", ""),
        (
            "reflectors_2_over_1",
            "2 live reflectors / 1 (added cost, each over as many plain spheres)",
            "linear: 2",
        ),
        ("reflectors_4_over_1", "4 live reflectors / 1 (added cost)", "linear: 4"),
        ("heavy_over_light", "6 faces at 128 px: 5M-triangle / 50k-triangle environment", "<= 2"),
        ("heavy_full_over_light", "the same without proxies (decimate=False)", ""),
        ("proxy_psnr_loss_db", "PSNR lost to proxies (dB, against the ray-traced truth)", "<= 1"),
        (
            "import_seconds",
            "seconds `import pvenvmap` adds to `import pyvista, pyvista.plotting`",
            "<= 0.2",
        ),
        ("first_frame_ratio", "first reflective frame / first plain frame", "<= 1.5"),
        (
            "localized_update_over_cubemap",
            "`localized`'s live update frame / the cube map's",
            "<= 1.3",
        ),
        (
            "default_still_over_plain",
            "the default's still frame / plain (`pvenvmap demo`'s scene)",
            "<= 1.1",
        ),
        ("default_drag_over_plain", "the default's frame during a drag / plain", "<= 1.3"),
        (
            "default_orbit_over_spheremap",
            "the default's scripted orbit frame / `spheremap`'s",
            "<= 1.5",
        ),
        (
            "default_16_first_frame_over_spheremap",
            "first frame of 16 default mirrors / 16 `spheremap` ones",
            "<= 2",
        ),
        ("default_16_drag_over_plain", "16 default mirrors, a drag's frame / plain", "<= 2"),
    ]
    cold = data.get("cold", {})
    interval = data.get("ci95", {})
    lines = [
        "| ratio | what | measured (95% CI of the median) | cold | target |",
        "| --- | --- | --- | --- | --- |",
    ]
    for key, what, target in rows:
        after_other = f"{cold[key]:.3f}" if key in cold else ""
        value = f"{data[key]:.3f}"
        if key in interval:
            value += f" ({interval[key][0]:.2f}-{interval[key][1]:.2f})"
        lines.append(f"| `{key}` | {what} | {value} | {after_other} | {target} |")
    ms = ", ".join(f"{k} {v:.1f}" for k, v in data["ms"].items())
    lines += [
        "",
        f"Frame medians (ms, {data['window'][0]}x{data['window'][1]}, {data['face']}-px faces, "
        f"{data['triangles']} environment triangles): {ms}.",
    ]
    return "\n".join(lines)


if __name__ == "__main__":
    kind, path = sys.argv[1], sys.argv[2]
    data = json.loads(Path(path).read_text())
    tables = {
        "chart": chart_table,
        "angular": angular_table,
        "bench": bench_table,
        "true_mirror": true_mirror_table,
    }
    print(tables[kind](data))

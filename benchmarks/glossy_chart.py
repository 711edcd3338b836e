"""Error against the glossy truth and cost, for every environment method, at roughness 0,
0.2 and 0.5: the chart's roughness axis as a table.

    python benchmarks/glossy_chart.py [--window N] [--resolution N]

The chart's "far" and "near" scenes (unlit, so that the ray-traced truth applies), their
sphere made a white PBR metal of each roughness; the truth reflects with the same material
(:mod:`pvenvmap.truth.glossy`: Monte Carlo GGX about the normal, Fresnel included).  Each
row: PSNR against the glossy truth, and the update frame's cost over the plain frame
(``update="always"``, frames interleaved with a plain plotter's).
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import pvenvmap  # noqa: F401
from pvenvmap.tools import measure, scenes

METHODS = ("spheremap", "cubemap", "localized", "pbr_static")


def material_scene(name: str, roughness: float):
    """The chart's scene ``name``, its reflectors a white PBR metal (scenes.add_chart_scene)."""
    # at "0" a PBR metal too (a hair of roughness: add_chart_scene keeps 0 a plain mirror),
    # so that the row shows the PBR shading's own error
    return lambda plotter, options: scenes.add_chart_scene(
        plotter, name, options, roughness=max(roughness, 1e-6)
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--window", type=int, default=192)
    parser.add_argument("--resolution", type=int, default=128)
    args = parser.parse_args()
    print("| scene | roughness | method | PSNR vs glossy truth (dB) | update / plain frame |")
    print("| --- | --- | --- | --- | --- |")
    for name in ("far", "near"):
        for roughness in (0.0, 0.2, 0.5):
            for method in METHODS:
                point = measure.measure(
                    material_scene(name, roughness),
                    scene=name,
                    method=method,
                    resolution=args.resolution,
                    window=args.window,
                )
                print(
                    f"| {name} | {roughness} | {method} | {point.psnr:.1f} | "
                    f"{point.frame_ms / point.plain_ms:.2f} |",
                    flush=True,
                )


if __name__ == "__main__":
    main()

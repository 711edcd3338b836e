"""What a rough material costs: a glossy reflector's update and idle frames against the same
reflector as a mirror (issue 18's target: a glossy update <= 1.3x the mirror update, idle
frames unchanged), on a scene of coloured objects on a floor, 640x480, each configuration
in its own plotter, frames interleaved.

    python benchmarks/glossy_cost.py [--frames N]

An update frame moves an object beside the reflector (every map recaptures); an idle frame
changes nothing.
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np

import pvenvmap  # noqa: F401
from pvenvmap.tools.glossy_bench import material_plotter, move
from pvenvmap.tools.measure import frame_seconds

MATERIALS = {
    "mirror": {},
    "pbr r=0": {"pbr": True, "metallic": 1.0, "roughness": 0.0},
    "pbr r=0.2": {"pbr": True, "metallic": 1.0, "roughness": 0.2},
    "pbr r=0.5": {"pbr": True, "metallic": 1.0, "roughness": 0.5},
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=9)
    args = parser.parse_args()
    for method in ("default", "cubemap", "spheremap", "localized"):
        options = True if method == "default" else {"method": method}
        plotters = {name: material_plotter(m, options=options) for name, m in MATERIALS.items()}
        times: dict[str, dict[str, list]] = {n: {"update": [], "idle": []} for n in plotters}
        for i in range(args.frames):
            for name, (pl, mover, _) in plotters.items():
                move(mover, i)
                times[name]["update"].append(frame_seconds(pl))
                times[name]["idle"].append(frame_seconds(pl))
        base = {k: np.median(v) for k, v in times["mirror"].items()}
        for name, kinds in times.items():
            update, idle = np.median(kinds["update"]), np.median(kinds["idle"])
            reflection = plotters[name][2]
            print(
                f"{method:9s} {name:10s} {reflection.method.name:9s} "
                f"faces {reflection.method.face_size:4d}: update {1000 * update:6.1f} ms "
                f"({update / base['update']:.2f}x the mirror's), idle {1000 * idle:6.1f} ms "
                f"({idle / base['idle']:.2f}x)",
                flush=True,
            )
        for pl, _, _ in plotters.values():
            pl.close()


if __name__ == "__main__":
    main()

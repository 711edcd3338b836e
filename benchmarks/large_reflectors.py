"""What a large reflector costs: add_mesh, the first frame, and a frame while it deforms.

Issue 19's targets: a deforming million-triangle reflector's frame <= 1.2x a plain actor's;
``add_mesh`` of it <= 0.5 s; ``add_mesh`` + first frame <= 2x the plain one for any reflector
up to a million triangles.  Scenes: a million-triangle sphere beside a cube over a floor
(640x480), its points moved every frame; a 512x512 warped Perlin-noise surface (concave)
beside a cube (1024x768).  Each variant runs in its own process, so that compiled shaders
and imports of one do not serve another; its deforming frames alternate with a plain
actor's, deforming the same way in the same process.

    python benchmarks/large_reflectors.py [deforming] [noise]
"""

from __future__ import annotations

import sys

from pvenvmap.tools.measure import in_fresh_process

SCRIPT = r"""
import json, os, sys, time
os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
import warnings
import numpy as np
import pyvista as pv
import pvenvmap
warnings.simplefilter("ignore", pvenvmap.ReflectionAccuracyWarning)
scene, variant = sys.argv[1], sys.argv[2]
options = {"plain": False, "default": True}.get(variant, {"method": variant})
if scene == "deforming":
    mesh = pv.Sphere(theta_resolution=1000, phi_resolution=502)
    base = mesh.points.copy()
    pl = pv.Plotter(off_screen=True, window_size=(640, 480))
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    pl.add_mesh(pv.Plane(center=(0, 0, -1.5), i_size=8, j_size=8), color="white")
else:
    noise = pv.perlin_noise(0.1, (1, 1, 1), (0, 0, 0))
    grid = pv.sample_function(noise, bounds=[0, 3.0, 0, 1.0, 0, 1.0], dim=(512, 512, 1))
    mesh = grid.warp_by_scalar("scalars", factor=10)
    pl = pv.Plotter(off_screen=True, window_size=(1024, 768))
    cube = pv.Cube(center=(1.5, 0.5, 1.0), x_length=0.3, y_length=0.3, z_length=0.3)
    pl.add_mesh(cube, color="red")
start = time.perf_counter()
pl.add_mesh(mesh, dynamic_reflection=options)
added = time.perf_counter()
if scene == "deforming":
    pl.camera_position = [(5, -5, 3), (0, 0, 0), (0, 0, 1)]
pl.show(auto_close=False)
shown = time.perf_counter()
frames, ratios = [], []
if scene == "deforming":
    # the deforming frame against a plain actor's deforming in the same process, frame
    # by frame: separate processes drift apart by more than what is measured
    plain_mesh = pv.Sphere(theta_resolution=1000, phi_resolution=502)
    plain = pv.Plotter(off_screen=True, window_size=(640, 480))
    plain.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    plain.add_mesh(pv.Plane(center=(0, 0, -1.5), i_size=8, j_size=8), color="white")
    plain.add_mesh(plain_mesh)
    plain.camera_position = pl.camera_position
    plain.show(auto_close=False)
    for i in range(7):
        times = []
        for m, p in ((mesh, pl), (plain_mesh, plain)):
            t = time.perf_counter()
            m.points[:] = base * (1 + 0.05 * np.sin(3 * base[:, 2:3] + 0.5 * i))
            p.render()
            times.append(time.perf_counter() - t)
        frames.append(times[0])
        ratios.append(times[0] / times[1])
    plain.close()
pl.close()
print(json.dumps({"add_mesh": added - start, "first_frame": shown - added,
                  "deforming_frame": float(np.median(frames)) if frames else None,
                  "deforming_over_plain": float(np.median(ratios)) if ratios else None}))
"""


def run(scene: str, variant: str) -> dict:
    return in_fresh_process(SCRIPT, scene, variant)


def main() -> None:
    for scene in sys.argv[1:] or ("deforming", "noise"):
        results = {v: run(scene, v) for v in ("plain", "default", "spheremap")}
        plain = results["plain"]
        for variant, r in results.items():
            total = r["add_mesh"] + r["first_frame"]
            line = (
                f"{scene:<9} {variant:<9} add_mesh {r['add_mesh']:.2f} s, first frame "
                f"{r['first_frame']:.2f} s, add+first over plain "
                f"{total / (plain['add_mesh'] + plain['first_frame']):.2f}"
            )
            if r["deforming_frame"] is not None:
                line += (
                    f", deforming frame {r['deforming_frame']:.3f} s "
                    f"({r['deforming_over_plain']:.2f}x a plain one's, interleaved)"
                )
            print(line, flush=True)


if __name__ == "__main__":
    main()

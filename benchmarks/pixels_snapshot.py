"""Render a fixed set of scenes with every method and save the images.

Run before and after a change that must not change pixels::

    python benchmarks/pixels_snapshot.py --save before.npz   # on the old code
    python benchmarks/pixels_snapshot.py --compare before.npz

The images are off-screen screenshots on this machine's renderer (Mesa
llvmpipe), so a comparison holds only on the same renderer.
tests/methods/test_unchanged_pixels.py compares against the snapshot taken
before the methods became registered classes.
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import pyvista as pv

import pvenvmap  # noqa: F401
from pvenvmap.diagnostics import quiet_accuracy_warnings

pv.OFF_SCREEN = True
METHODS = ("spheremap", "spheremap_vertex", "cubemap", "pbr_static")
CAMERAS = {
    "front": [(0.0, 0.0, 4.0), (0, 0, 0), (0, 1, 0)],
    "oblique": [(3.0, 2.0, 2.5), (0, 0, 0), (0, 0, 1)],
}


def render(method: str, camera: str, options: dict) -> np.ndarray:
    pl = pv.Plotter(off_screen=True, window_size=(160, 120))
    try:
        pl.background_color = (0.1, 0.2, 0.3)
        pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
        pl.add_mesh(pv.Cone(center=(-3, 0, 0)), color="green")
        pl.add_mesh(pv.Sphere(radius=0.5, center=(0, 3, -1)), color="yellow")
        with quiet_accuracy_warnings():
            pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": method, **options})
        pl.camera_position = CAMERAS[camera]
        pl.reset_camera_clipping_range()
        pl.render()
        return pl.screenshot()
    finally:
        pl.close()


def snapshot() -> dict[str, np.ndarray]:
    out = {}
    for method in METHODS:
        for camera in CAMERAS:
            out[f"{method}-{camera}"] = render(method, camera, {"resolution": 64})
        if method != "pbr_static":
            out[f"{method}-auto-lit"] = render(method, "oblique", {"reflectivity": 0.6})
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--save")
    parser.add_argument("--compare")
    args = parser.parse_args()
    images = snapshot()
    if args.save:
        np.savez_compressed(args.save, **images)
    if args.compare:
        old = np.load(args.compare)
        worst = 0
        for name, image in images.items():
            diff = np.abs(image.astype(int) - old[name].astype(int))
            differing = np.count_nonzero(diff.any(-1))
            print(f"{name:28s} max {diff.max():3d}  pixels differing {differing}")
            worst = max(worst, int(diff.max()))
        return 1 if worst else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())

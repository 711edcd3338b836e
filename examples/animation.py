"""
A moving mirror, as a GIF and a movie
=====================================

A mirror that moves through a colour-mapped scene, saved as a GIF and a movie.

Run it as::

    python examples/animation.py [--gif PATH] [--movie PATH] [--frames N] [--quick]

Each frame moves the reflector and turns the camera; the reflection follows
both.  ``open_gif`` and ``open_movie`` (MP4 through imageio-ffmpeg) write the
frames; a progress bar counts them.
"""

from __future__ import annotations

import argparse
import math
import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np
import pyvista as pv
from tqdm import tqdm

import pvenvmap  # noqa: F401  (enables dynamic_reflection=)

CAMERA = [(9.0, -7.0, 5.0), (0.0, 0.0, 0.8), (0.0, 0.0, 1.0)]


def scene(pl: pv.Plotter) -> pv.Actor:
    """Colour-mapped columns on a floor; returns the mirror."""
    pl.set_background("#1d2230")
    floor = pv.Plane(i_size=14, j_size=14, i_resolution=28, j_resolution=28)
    floor["height"] = np.hypot(floor.points[:, 0], floor.points[:, 1])
    pl.add_mesh(floor, scalars="height", cmap="magma", show_scalar_bar=False)
    for k in range(8):
        angle = 2 * math.pi * k / 8
        column = pv.Cylinder(
            center=(4 * math.cos(angle), 4 * math.sin(angle), 1.0), direction=(0, 0, 1), height=2
        )
        column["z"] = column.points[:, 2]
        pl.add_mesh(column, scalars="z", cmap="turbo", show_scalar_bar=False)
    return pl.add_mesh(pv.Sphere(radius=0.9, center=(0, 0, 1.0)), dynamic_reflection=True)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(
        description="A mirror moving through a colour-mapped scene, saved as a GIF and a movie."
    )
    parser.add_argument("--gif", default="animation.gif")
    parser.add_argument("--movie", default="animation.mp4")
    parser.add_argument("--frames", type=int, default=72)
    parser.add_argument("--quick", action="store_true", help="a small window and 6 frames")
    args = parser.parse_args(argv)
    frames = 6 if args.quick else args.frames
    size = (320, 240) if args.quick else (960, 720)
    for path, opener in ((args.gif, "open_gif"), (args.movie, "open_movie")):
        pl = pv.Plotter(off_screen=True, window_size=size)
        mirror = scene(pl)
        pl.camera_position = CAMERA
        getattr(pl, opener)(path)
        for i in tqdm(range(frames), desc=path, unit="frame"):
            t = 2 * math.pi * i / frames
            mirror.position = (2.0 * math.cos(t), 2.0 * math.sin(t), 0.3 * math.sin(2 * t))
            pl.camera.azimuth += 360 / frames / 4
            pl.write_frame()
        pl.close()
        print("wrote", path)


if __name__ == "__main__":
    main()

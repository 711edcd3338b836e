"""Fraction of reflector pixels showing the wall the analytic reflection predicts.

    python benchmarks/room_match.py

The same check as tests/methods/test_room.py, printed for every method and camera.
"""

from __future__ import annotations

import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np
import pyvista as pv

import pvenvmap
from pvenvmap.tools import regimes, scenes
from pvenvmap.truth import room


def main():
    names = ("front", "oblique", "below")
    print("Matching pixels: away from wall edges (as the tests judge) / every reflector pixel.")
    print()
    print("| method | " + " | ".join(names) + " |")
    print("| --- |" + " --- |" * len(names))
    for method in pvenvmap.methods.ENVIRONMENT_METHODS:
        cells = []
        for camera in scenes.ROOM_CAMERAS:
            pl = pv.Plotter(off_screen=True, window_size=(regimes.ROOM_WINDOW,) * 2)
            reflector = regimes.add_room_mirror(pl, method=method)
            pl.camera_position = camera
            image = pl.screenshot()
            fraction, pred = regimes.room_match(pl, reflector, image)
            shown = room.classify(image, scenes.WALL_COLORS)
            every = float(np.mean(shown[pred.reflector] == pred.wall[pred.reflector]))
            pl.close()
            cells.append(f"{fraction:.2%} / {every:.2%}")
        print(f"| {method} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()

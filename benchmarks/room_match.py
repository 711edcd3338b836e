"""Fraction of reflector pixels showing the wall the analytic reflection predicts.

    python benchmarks/room_match.py

The same check as tests/test_render_room.py, printed for every method and camera.
"""

from __future__ import annotations

import os
import sys

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

import numpy as np

import pvenvmap
from pvenvmap import roomcheck, scenes
from tests.test_render_room import CAMERAS, frame, match_fraction, room_plotter


def main():
    names = ("front", "oblique", "below")
    print("Matching pixels: away from wall edges (as the tests judge) / every reflector pixel.")
    print()
    print("| method | " + " | ".join(names) + " |")
    print("| --- |" + " --- |" * len(names))
    for method in pvenvmap.METHODS:
        cells = []
        for camera in CAMERAS:
            pl, reflector = room_plotter(method=method)
            pl.camera_position = camera
            image = frame(pl)
            fraction, pred = match_fraction(pl, reflector, image)
            shown = roomcheck.classify(image, scenes.WALL_COLORS)
            every = float(np.mean(shown[pred.reflector] == pred.wall[pred.reflector]))
            pl.close()
            cells.append(f"{fraction:.2%} / {every:.2%}")
        print(f"| {method} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()

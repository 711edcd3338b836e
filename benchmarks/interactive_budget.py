"""A drag while the scene itself changes: what the window's face budget buys.

Four default mirror spheres on a floor (640x480) and a ball that moves on every frame of a
drag (``DesiredUpdateRate`` 15): each mirror's map changes every frame.  For each value of
``plotter.reflections.interactive_faces`` (``None``: no limit), the median interactive
frame over the same scene without reflections, interleaved frame by frame, and the pixels
of the still frame after the drag that differ from a fresh plotter's at the same scene.

    python benchmarks/interactive_budget.py
"""

from __future__ import annotations

import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import warnings

import numpy as np
import pyvista as pv

import pvenvmap
from pvenvmap.tools.measure import frame_seconds

CAMERA = [(0.0, -9.0, 4.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]


def scene(options, ball_at=(0.0, 0.0, 1.2)):
    pl = pv.Plotter(off_screen=True, window_size=(640, 480))
    pl.add_mesh(pv.Plane(center=(0, 0, -1.0), i_size=12, j_size=12), color="white")
    ball = pl.add_mesh(pv.Sphere(radius=0.4), color="red")
    ball.position = ball_at
    for i, x in enumerate((-2.4, -0.8, 0.8, 2.4)):
        sphere = pv.Sphere(radius=0.9 if i == 1 else 0.6, center=(x, 0, 0))
        pl.add_mesh(sphere, color="lightblue", dynamic_reflection=options)
    pl.camera_position = CAMERA
    return pl, ball


def run(faces, frames: int = 8) -> tuple[float, float]:
    pl, ball = scene(True)
    plain, plain_ball = scene(False)
    pl.reflections.interactive_faces = faces
    for p in (pl, plain):
        p.screenshot()
        p.render_window.SetDesiredUpdateRate(15.0)
        p.render()
    ratios = []
    for i in range(frames):
        for b in (ball, plain_ball):
            b.position = (0.3 * np.sin(0.5 * i), 0.0, 1.2)
        ratios.append(frame_seconds(pl) / frame_seconds(plain))
    for p in (pl, plain):
        p.render_window.SetDesiredUpdateRate(0.0001)
    pl.render()
    image = pl.screenshot().astype(int)
    fresh, _ = scene(True, ball_at=ball.position)
    expected = fresh.screenshot().astype(int)
    for p in (pl, plain, fresh):
        p.close()
    return float(np.median(ratios)), float(np.mean(np.abs(image - expected).max(axis=2) > 2))


def main() -> None:
    warnings.simplefilter("ignore", pvenvmap.ReflectionAccuracyWarning)
    for faces in (None, 6, 2, 0):
        ratio, wrong = run(faces)
        print(
            f"interactive_faces={faces!s:<4} a drag's frame {ratio:.2f}x plain; "
            f"the still frame after: {wrong:.2%} of the window unlike a fresh plotter's"
        )


if __name__ == "__main__":
    main()

"""
A first reflective scene
========================

A mirror torus among coloured objects: one image, then an orbit in which the camera and the
mirror both move and the reflection follows.

Run it as::

    python examples/reflective_scene.py [--output PNG] [--gif GIF] [--quick]
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import pyvista as pv

import pvenvmap  # noqa: F401  (enables dynamic_reflection=)


def build(*, quick: bool = False) -> tuple[pv.Plotter, pv.Actor]:
    """The scene: a floor, a cube, a cone and a cylinder around a mirror torus."""
    pl = pv.Plotter(off_screen=True, window_size=(320, 240) if quick else (640, 480))
    pl.set_background("#87a8d0")
    pl.add_mesh(pv.Plane(center=(0, 0, -1.1), i_size=12, j_size=12), color="#d8d8d0")
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="tomato", smooth_shading=True)
    pl.add_mesh(
        pv.Cone(center=(-3, 0.5, 0), direction=(0, 0, 1), height=2, radius=0.8), color="gold"
    )
    pl.add_mesh(pv.Cylinder(center=(0, 3, 0), direction=(0, 0, 1), radius=0.7), color="seagreen")
    mirror = pl.add_mesh(
        pv.ParametricTorus(ringradius=0.9, crosssectionradius=0.35).rotate_x(55),
        dynamic_reflection=True,
    )
    pl.camera_position = [(6.5, -5.5, 3.5), (0, 0, 0), (0, 0, 1)]
    return pl, mirror


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description="A mirror torus among coloured objects.")
    parser.add_argument("--output", default="reflective_scene.png")
    parser.add_argument("--gif", default="reflective_scene.gif")
    parser.add_argument("--quick", action="store_true", help="a small window and 8 frames")
    args = parser.parse_args(argv)
    pl, mirror = build(quick=args.quick)
    reflection = pl.reflections[mirror]
    pl.screenshot(args.output)
    print("method:", reflection.method.name, "-", reflection.reason)

    pl.open_gif(args.gif)
    frames = 8 if args.quick else 24
    for _ in range(frames):
        pl.camera.azimuth += 360 / frames
        mirror.rotate_z(5)  # the reflector moves too; the reflection follows
        pl.write_frame()
    pl.close()
    print("wrote", args.output, "and", args.gif)


if __name__ == "__main__":
    main()

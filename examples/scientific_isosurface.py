"""
A reflective isosurface
=======================

A reflective isosurface among colour-mapped slices of the same field.

Run it as::

    python examples/scientific_isosurface.py [--output PATH] [--quick] [--plain]

The field is computed (three Gaussian sources and a wave), so the example
needs no download.  The isosurface mirrors the slices around it: where it
folds, ``method="auto"`` gives it a distance-corrected map that sees its own
surface (``plotter.reflections[actor].reason`` says why).
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np
import pyvista as pv

import pvenvmap  # noqa: F401  (enables dynamic_reflection=)


def field(n: int) -> pv.ImageData:
    """A scalar field on an ``n``-cubed grid over [-2, 2]^3."""
    grid = pv.ImageData(dimensions=(n, n, n), spacing=(4 / (n - 1),) * 3, origin=(-2, -2, -2))
    x, y, z = grid.points.T
    sources = [((-0.7, 0.0, 0.0), 1.0), ((0.8, 0.4, 0.2), 0.8), ((0.0, -0.6, 0.7), 0.7)]
    value = sum(
        a * np.exp(-((x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2) / 0.35)
        for c, a in sources
    )
    grid.point_data["density"] = value + 0.05 * np.sin(3 * x) * np.cos(3 * y)
    return grid


def build(*, quick: bool, plain: bool) -> pv.Plotter:
    """The plotter: slices on three walls of the box, the isosurface in the middle."""
    grid = field(40 if quick else 90)
    pl = pv.Plotter(off_screen=True, window_size=(320, 240) if quick else (1024, 768))
    pl.set_background("white")
    for normal, origin in (
        ((1, 0, 0), (-1.9, 0, 0)),
        ((0, 1, 0), (0, 1.9, 0)),
        ((0, 0, 1), (0, 0, -1.9)),
    ):
        pl.add_mesh(
            grid.slice(normal=normal, origin=origin),
            scalars="density",
            cmap="viridis",
            lighting=False,
            show_scalar_bar=False,
        )
    surface = grid.contour([0.45], scalars="density")
    options = False if plain else {"resolution": 128 if quick else 256}
    actor = pl.add_mesh(surface, color="white", dynamic_reflection=options)
    pl.camera_position = [(5.5, -5.0, 3.5), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
    if not plain:
        print("method:", pl.reflections[actor].method.name, "-", pl.reflections[actor].reason)
    return pl


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(
        description="A reflective isosurface among colour-mapped slices of the same field."
    )
    parser.add_argument("--output", default="scientific_isosurface.png")
    parser.add_argument("--quick", action="store_true", help="a small grid and window")
    parser.add_argument("--plain", action="store_true", help="no reflection, for comparison")
    args = parser.parse_args(argv)
    pl = build(quick=args.quick, plain=args.plain)
    pl.show(screenshot=args.output)  # renders, saves and closes
    print("wrote", args.output)


if __name__ == "__main__":
    main()

"""
A rough metal isosurface
========================

The same isosurface of a computed field three times, as PBR metal of roughness 0, 0.25 and
0.5, among colour-mapped slices and under the default light kit.

Run it as::

    python examples/glossy_isosurface.py [--output PATH] [--quick]

With ``pbr=True`` the material drives the reflection as VTK's PBR model does: roughness
blurs the live map by the GGX lobe (and makes it smaller: ``method.face_size``), the
metal's base colour tints it, and the lights show as highlights sized by roughness.
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np
import pyvista as pv

import pvenvmap  # noqa: F401  (enables dynamic_reflection=)


def blob(n: int, centre) -> pv.PolyData:
    """An isosurface of two Gaussian sources, about ``centre``."""
    grid = pv.ImageData(dimensions=(n, n, n), spacing=(2.4 / (n - 1),) * 3, origin=(-1.2,) * 3)
    x, y, z = grid.points.T
    value = np.exp(-((x - 0.3) ** 2 + y**2 + z**2) / 0.2) + np.exp(
        -((x + 0.35) ** 2 + (y - 0.2) ** 2 + (z + 0.1) ** 2) / 0.15
    )
    grid.point_data["density"] = value
    return grid.contour([0.5], scalars="density").translate(centre)


def build(*, quick: bool) -> pv.Plotter:
    pl = pv.Plotter(off_screen=True, window_size=(360, 200) if quick else (1200, 640))
    pl.set_background("black", top="#6b7fa6")
    floor = pv.Plane(center=(0, 0, -1.1), i_size=10, j_size=5, i_resolution=40, j_resolution=20)
    floor["x"] = floor.points[:, 0] + np.sin(3 * floor.points[:, 1])
    pl.add_mesh(floor, scalars="x", cmap="viridis", show_scalar_bar=False)
    pl.add_mesh(pv.Cube(center=(0, 2.2, 0), x_length=8, y_length=0.2, z_length=2), color="tan")
    n = 30 if quick else 70
    for k, roughness in enumerate((0.0, 0.25, 0.5)):
        actor = pl.add_mesh(
            blob(n, ((k - 1) * 2.6, 0.0, 0.0)),
            color="#e0c080",
            pbr=True,
            metallic=1.0,
            roughness=roughness,
            dynamic_reflection=True,
        )
        reflection = pl.reflections[actor]
        print(f"roughness {roughness}: {reflection.method.name} - {reflection.reason}")
    pl.camera_position = [(0.0, -7.5, 2.5), (0.0, 0.0, -0.2), (0.0, 0.0, 1.0)]
    return pl


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description="A rough metal isosurface, three roughnesses.")
    parser.add_argument("--output", default="glossy_isosurface.png")
    parser.add_argument("--quick", action="store_true", help="a small grid and window")
    args = parser.parse_args(argv)
    pl = build(quick=args.quick)
    pl.show(screenshot=args.output)  # renders, saves and closes
    print("wrote", args.output)


if __name__ == "__main__":
    main()

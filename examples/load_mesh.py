"""
Any mesh file as a mirror
=========================

Any mesh file as a mirror: PyVista's readers, or trimesh's for what they do not read.

Run it as::

    python examples/load_mesh.py PATH [--output PATH] [--quick] [--plain]

STL, PLY, OBJ, VTK/VTP/VTU and the other formats ``pyvista.read`` knows are
read by it; GLB/GLTF, OFF and the rest of trimesh's formats by trimesh.  The
mesh is scaled to fit the scene and placed among coloured objects.
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import pyvista as pv

import pvenvmap  # noqa: F401  (enables dynamic_reflection=)
from pvenvmap.tools.scenes import fitted, read_mesh


def build(path: str, *, quick: bool = False, plain: bool = False) -> pv.Plotter:
    """The mesh at ``path``, scaled to fit, as a mirror on a tiled floor among objects."""
    mesh = fitted(read_mesh(path))
    pl = pv.Plotter(off_screen=True, window_size=(320, 240) if quick else (1024, 768))
    pl.set_background("#a9c4e0")
    floor = pv.Plane(center=(0, 0, -1.4), i_size=14, j_size=14, i_resolution=14, j_resolution=14)
    floor.cell_data["tile"] = [(i + i // 14) % 2 for i in range(floor.n_cells)]
    pl.add_mesh(floor, scalars="tile", cmap=["#3a3f4a", "#d9d4c7"], show_scalar_bar=False)
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="tomato")
    pl.add_mesh(pv.Sphere(radius=0.8, center=(-3, 0.5, 0)), color="gold")
    pl.add_mesh(pv.Cone(center=(0, 3, 0), direction=(0, 0, 1)), color="seagreen")
    pl.add_mesh(mesh, color="white", dynamic_reflection=not plain)
    pl.camera_position = [(6.0, -5.5, 3.5), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
    return pl


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(
        description="Any mesh file as a mirror, read by PyVista or trimesh."
    )
    parser.add_argument("path", help="a mesh file")
    parser.add_argument("--output", default="load_mesh.png")
    parser.add_argument("--quick", action="store_true", help="a small window")
    parser.add_argument("--plain", action="store_true", help="no reflection, for comparison")
    args = parser.parse_args(argv)
    pl = build(args.path, quick=args.quick, plain=args.plain)
    pl.show(screenshot=args.output)  # renders, saves and closes
    print("wrote", args.output)


if __name__ == "__main__":
    main()

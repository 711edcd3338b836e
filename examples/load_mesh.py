"""Any mesh file as a mirror: PyVista's readers, or trimesh's for what they do not read.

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


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("path", help="a mesh file")
    parser.add_argument("--output", default="load_mesh.png")
    parser.add_argument("--quick", action="store_true", help="a small window")
    parser.add_argument("--plain", action="store_true", help="no reflection, for comparison")
    args = parser.parse_args(argv)
    mesh = fitted(read_mesh(args.path))
    pl = pv.Plotter(off_screen=True, window_size=(320, 240) if args.quick else (1024, 768))
    pl.set_background("#a9c4e0")
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="tomato")
    pl.add_mesh(pv.Sphere(radius=0.8, center=(-3, 0.5, 0)), color="gold")
    pl.add_mesh(pv.Cone(center=(0, 3, 0), direction=(0, 0, 1)), color="seagreen")
    pl.add_mesh(mesh, color="white", dynamic_reflection=not args.plain)
    pl.camera_position = [(6.0, -5.5, 3.5), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
    pl.screenshot(args.output)
    pl.close()
    print("wrote", args.output)


if __name__ == "__main__":
    main()

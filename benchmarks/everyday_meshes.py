"""Everyday meshes as mirrors over a near floor, against the true mirror.

PyVista's bundled meshes and parametric surfaces, each scaled to a length of 3 and centred,
as ``dynamic_reflection=True`` mirrors (and as ``cubemap`` ones) over a floor 1.6 below the
centre with a red ball, a blue cube and a green cone round them, all within 4 reflector radii:
nothing far (:func:`pvenvmap.tools.scenes.add_near_floor_scene`).  Unlit, 300x225.  Prints
the rows of docs/accuracy.md's table "Everyday meshes over a near floor": PSNR (dB) and wrong
pixels against the ray-traced true mirror (``mode="surface"``).

    python benchmarks/everyday_meshes.py [name ...]
"""

from __future__ import annotations

import os
import sys

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np
import pyvista as pv
from pyvista import examples

import pvenvmap  # noqa: F401
from pvenvmap.diagnostics import quiet_accuracy_warnings
from pvenvmap.tools.measure import error_against_truth
from pvenvmap.tools.scenes import add_near_floor_scene

MESHES = {
    "airplane": examples.load_airplane,
    "ant": examples.load_ant,
    "random hills": examples.load_random_hills,
    "hexbeam": examples.load_hexbeam,
    "torus": lambda: pv.ParametricTorus().clean(),
    "bowl": lambda: pv.Sphere(radius=1.0).clip(normal="z", value=0.3),
    "open cylinder": lambda: pv.Cylinder(capping=False, height=2.0).triangulate().subdivide(2),
    "Klein bottle": pv.ParametricKlein,
    "supertoroid": lambda: pv.ParametricSuperToroid(n1=0.5, n2=0.5),
    "parametric random hills": lambda: pv.ParametricRandomHills().clean(),
    "Boy's surface": pv.ParametricBoy,
    "cone": lambda: pv.Cone(resolution=60).triangulate(),
}


def fitted(mesh: pv.DataSet) -> pv.PolyData:
    """The mesh's surface, its length 3, centred on the origin."""
    if not isinstance(mesh, pv.PolyData):
        mesh = mesh.extract_surface(algorithm="dataset_surface")
    mesh = mesh.scale(3.0 / mesh.length)
    return mesh.translate(-np.asarray(mesh.center))


@quiet_accuracy_warnings()
def error(mesh: pv.PolyData, options) -> dict:
    """PSNR and wrong pixels of ``mesh`` as a mirror with ``options`` in the scene."""
    pl = pv.Plotter(off_screen=True, window_size=(300, 225), lighting="none")
    try:
        add_near_floor_scene(pl)
        pl.add_mesh(mesh, dynamic_reflection=options)
        pl.render()
        image = pl.screenshot(return_img=True)[..., :3] / 255.0
        measured, _ = error_against_truth(image, pl, mode="surface")
        return measured
    finally:
        pl.close()


def main() -> None:
    names = sys.argv[1:] or list(MESHES)
    print("| mesh (cells) | default | `cubemap` |")
    print("| --- | --- | --- |")
    for name in names:
        mesh = fitted(MESHES[name]())
        cells = [error(mesh, options) for options in (True, {"method": "cubemap"})]
        text = [f"{e['psnr']:.2f} / {100 * e['wrong_fraction']:.1f}%" for e in cells]
        print(f"| {name} ({mesh.n_cells:,}) | {text[0]} | {text[1]} |", flush=True)


if __name__ == "__main__":
    main()

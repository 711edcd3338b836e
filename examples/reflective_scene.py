"""A mirror sphere among coloured objects: one image and an orbit GIF.

Run ``python examples/reflective_scene.py``; it writes ``reflective_scene.png``
and ``reflective_scene.gif`` next to where it is run.
"""

from __future__ import annotations

import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import pyvista as pv

import pvenvmap  # noqa: F401  (enables dynamic_reflection=)

pl = pv.Plotter(off_screen=True, window_size=(640, 480))
pl.set_background("#87a8d0")
pl.add_mesh(pv.Plane(center=(0, 0, -1.1), i_size=12, j_size=12), color="#d8d8d0")
pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="tomato", smooth_shading=True)
pl.add_mesh(pv.Cone(center=(-3, 0.5, 0), direction=(0, 0, 1), height=2, radius=0.8), color="gold")
pl.add_mesh(pv.Cylinder(center=(0, 3, 0), direction=(0, 0, 1), radius=0.7), color="seagreen")
mirror = pl.add_mesh(
    pv.ParametricTorus(ringradius=0.9, crosssectionradius=0.35).rotate_x(55),
    dynamic_reflection={"method": "spheremap"},
)
pl.camera_position = [(6.5, -5.5, 3.5), (0, 0, 0), (0, 0, 1)]
pl.screenshot("reflective_scene.png")

pl.open_gif("reflective_scene.gif")
for _ in range(24):
    pl.camera.azimuth += 15
    mirror.rotate_z(5)  # the reflector moves too; the reflection follows
    pl.write_frame()
pl.close()
print("wrote reflective_scene.png and reflective_scene.gif")

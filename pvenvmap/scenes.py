"""Built-in scenes: the demo, and the coloured room the tests measure against."""

from __future__ import annotations

import numpy as np
import pyvista as pv

WALL_COLORS = (
    (1.0, 0.0, 0.0),  # -x
    (0.0, 1.0, 0.0),  # +x
    (0.0, 0.0, 1.0),  # -y
    (1.0, 1.0, 0.0),  # +y
    (0.0, 1.0, 1.0),  # -z
    (1.0, 0.0, 1.0),  # +z
)
"""Unlit wall colours, indexed like :func:`pvenvmap.rays.ray_box_exit`."""


def add_room(plotter, *, half_size: float = 10.0, center=(0.0, 0.0, 0.0), resolution: int = 1):
    """Six unlit walls of distinct colours around ``center``.

    Parameters
    ----------
    plotter : pyvista.Plotter
    half_size : float, default: 10.0
    center : (3,) float
    resolution : int, default: 1
        Quads along each wall edge.

    Returns
    -------
    list of pyvista.Actor
        In wall order (-x, +x, -y, +y, -z, +z).
    """
    c = np.asarray(center, dtype=float)
    actors = []
    for wall, color in enumerate(WALL_COLORS):
        axis, sign = wall // 2, (1.0 if wall % 2 else -1.0)
        normal = np.zeros(3)
        normal[axis] = sign
        plane = pv.Plane(
            center=c + half_size * normal,
            direction=-normal,
            i_size=2 * half_size,
            j_size=2 * half_size,
            i_resolution=resolution,
            j_resolution=resolution,
        )
        actors.append(plotter.add_mesh(plane, color=color, lighting=False, name=f"wall{wall}"))
    return actors


def room_bounds(half_size: float = 10.0, center=(0.0, 0.0, 0.0)) -> np.ndarray:
    """Bounds ``(xmin, xmax, ...)`` of :func:`add_room`'s walls."""
    c = np.asarray(center, dtype=float)
    return np.column_stack([c - half_size, c + half_size]).ravel()


def add_demo_scene(plotter, *, method: str = "spheremap") -> object:
    """A mirror sphere among coloured objects on a checker floor.

    Returns
    -------
    pyvista.Actor
        The reflector.
    """
    floor = pv.Plane(center=(0, 0, -1.2), i_size=14, j_size=14, i_resolution=14, j_resolution=14)
    checker = (np.add.outer(np.arange(14), np.arange(14)) % 2).ravel()
    floor.cell_data["checker"] = checker
    plotter.add_mesh(floor, scalars="checker", cmap=["#303040", "#e8e8e8"], show_scalar_bar=False)
    objects = [
        (pv.Cube(center=(3.0, 0.0, 0.0)), "tomato"),
        (pv.Cone(center=(-3.0, 0.5, 0.0), direction=(0, 0, 1), height=2.0, radius=0.8), "gold"),
        (pv.Cylinder(center=(0.0, 3.2, 0.0), direction=(0, 0, 1), radius=0.7), "seagreen"),
        (pv.Sphere(radius=0.8, center=(0.5, -3.0, 0.0)), "royalblue"),
        (
            pv.ParametricTorus(ringradius=1.0, crosssectionradius=0.3).translate((-2.5, -2.5, 0.0)),
            "orchid",
        ),
    ]
    for mesh, color in objects:
        plotter.add_mesh(mesh, color=color, smooth_shading=True)
    plotter.set_background("#87a8d0")
    return plotter.add_mesh(
        pv.Sphere(radius=1.2, theta_resolution=96, phi_resolution=96),
        dynamic_reflection={"method": method},
    )

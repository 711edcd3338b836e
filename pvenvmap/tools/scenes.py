"""Built-in scenes: the demo, and the coloured room the tests measure against."""

from __future__ import annotations

from pathlib import Path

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
"""Unlit wall colours, indexed like :func:`pvenvmap.geometry.camera_rays.ray_box_exit`."""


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


ROOM_CAMERAS = (
    ((0.0, 0.0, 4.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
    ((3.0, 2.0, 2.5), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
    ((-2.5, -3.0, -1.5), (0.0, 0.0, 0.0), (1.0, 0.0, 0.0)),
)
"""Camera positions ``(eye, focus, up)`` of the room measurements: front, oblique, below."""


def room_bounds(half_size: float = 10.0, center=(0.0, 0.0, 0.0)) -> np.ndarray:
    """Bounds ``(xmin, xmax, ...)`` of :func:`add_room`'s walls."""
    c = np.asarray(center, dtype=float)
    return np.column_stack([c - half_size, c + half_size]).ravel()


def add_demo_scene(
    plotter: pv.Plotter, *, method: str = "auto", mesh: pv.DataSet | None = None
) -> object:
    """A mirror (a sphere, or ``mesh``) among coloured objects on a checker floor.

    Returns
    -------
    pyvista.Actor
        The reflector.
    """
    floor = pv.Plane(center=(0, 0, -2.5), i_size=14, j_size=14, i_resolution=14, j_resolution=14)
    checker = (np.add.outer(np.arange(14), np.arange(14)) % 2).ravel()
    floor.cell_data["checker"] = checker
    plotter.add_mesh(floor, scalars="checker", cmap=["#303040", "#e8e8e8"], show_scalar_bar=False)
    objects = [
        (pv.Cube(center=(3.0, 0.0, 0.0)), "tomato"),
        (pv.Cone(center=(-3.5, 0.5, 0.0), direction=(0, 0, 1), height=2.0, radius=0.8), "gold"),
        (pv.Cylinder(center=(0.0, 3.2, 0.0), direction=(0, 0, 1), radius=0.7), "seagreen"),
        (pv.Sphere(radius=0.8, center=(0.5, -3.5, 0.0)), "royalblue"),
        (
            pv.ParametricTorus(ringradius=1.0, crosssectionradius=0.3).translate((-3.0, -3.0, 0.0)),
            "orchid",
        ),
    ]
    for shape, color in objects:
        plotter.add_mesh(shape, color=color, smooth_shading=True)
    plotter.set_background("#87a8d0")
    if mesh is None:
        mesh = pv.Sphere(radius=1.2, theta_resolution=96, phi_resolution=96)
    return plotter.add_mesh(
        mesh,
        dynamic_reflection={"method": method},
    )


NEAR_FLOOR_CAMERA = [(3.5, -4.5, 2.8), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
"""The camera of :func:`add_near_floor_scene` (``(eye, focus, up)``)."""


def add_near_floor_scene(plotter: pv.Plotter) -> None:
    """What surrounds a mirror at the origin in everyday scenes, every object near it: a
    floor 1.6 below, a red ball, a blue cube and a green cone within 4 radii of a mirror
    3 long, all unlit, on a white background, seen from :data:`NEAR_FLOOR_CAMERA`
    (``benchmarks/everyday_meshes.py``, docs/accuracy.md)."""
    plotter.set_background("white")
    floor = pv.Plane(center=(0, 0, -1.6), i_size=10, j_size=10)
    plotter.add_mesh(floor, color="tan", lighting=False)
    plotter.add_mesh(pv.Sphere(radius=0.5, center=(2.2, 0.5, 0)), color="red", lighting=False)
    plotter.add_mesh(pv.Cube(center=(-1.8, -2.0, 0)), color="blue", lighting=False)
    cone = pv.Cone(center=(0, 2.5, 0.5), direction=(0, 0, 1))
    plotter.add_mesh(cone, color="green", lighting=False)
    plotter.camera_position = NEAR_FLOOR_CAMERA


def direction_sky(
    radius: float = 40.0, center=(0.0, 0.0, 0.0), resolution: int = 180
) -> pv.PolyData:
    """A sphere coloured by direction from its centre: ``rgb = (1 + d) / 2``.

    Seen in a mirror centred on ``center``, each pixel's colour encodes the
    direction the reflection looked up (:func:`pvenvmap.truth.metrics.decode_direction`).
    """
    sky = pv.Sphere(
        radius=radius, center=center, theta_resolution=resolution, phi_resolution=resolution
    )
    d = (sky.points - np.asarray(center)) / radius
    sky.point_data["rgb"] = np.round((0.5 + 0.5 * d) * 255).astype(np.uint8)
    return sky


CHART_SCENES = ("far", "near", "concave", "two", "floor")


def add_chart_scene(
    plotter: pv.Plotter, name: str, options: dict, *, roughness: float = 0.0
) -> list:
    """One of the chart's scenes, unlit so the ray-traced truth applies.

    Parameters
    ----------
    plotter : pyvista.Plotter
    name : {"far", "near", "concave", "two", "floor"}
        ``far``: a sphere in a large room with distant objects; ``near``:
        objects within two radii of the sphere; ``concave``: a bowl that
        sees itself; ``two``: two spheres that see each other; ``floor``: a
        flat mirror floor under a few objects.
    options : dict or False
        ``dynamic_reflection`` options for the reflectors; ``False`` draws
        them as plain actors (the benchmark's baseline frame).
    roughness : float, default: 0.0
        Above 0, the reflectors are a white PBR metal of that roughness (the glossy truth,
        :mod:`pvenvmap.truth.glossy`, reflects with the same material) and the lights
        are removed: the truth models none, and the scene itself is unlit.

    Returns
    -------
    list of pyvista.Actor
        The reflectors.
    """
    if name not in CHART_SCENES:
        raise ValueError(f"scene must be one of {CHART_SCENES}, got {name!r}")
    plotter.background_color = (0.05, 0.05, 0.08)
    add_room(plotter, half_size=30.0, resolution=4)
    far = [((14, 6, 2), "orange"), ((-12, -9, 4), "white"), ((3, 15, -5), "purple")]
    for center, color in far:
        plotter.add_mesh(
            pv.Cube(center=center, x_length=5, y_length=5, z_length=5), color=color, lighting=False
        )
    sphere = pv.Sphere(radius=1.0, theta_resolution=96, phi_resolution=96)
    if name == "far":
        reflectors = [plotter.add_mesh(sphere, dynamic_reflection=options)]
    elif name == "near":
        plotter.add_mesh(
            pv.Cube(center=(1.9, 0.4, 0.0), x_length=0.8, y_length=0.8, z_length=0.8),
            color="white",
            lighting=False,
        )
        plotter.add_mesh(
            pv.Sphere(radius=0.5, center=(-0.6, 1.8, 0.5)), color="orange", lighting=False
        )
        plotter.add_mesh(
            pv.Plane(center=(0, 0, -1.05), i_size=6, j_size=6), color="gray", lighting=False
        )
        reflectors = [plotter.add_mesh(sphere, dynamic_reflection=options)]
    elif name == "floor":
        for center, color in (((1.0, 0.5, 0.0), "tomato"), ((-1.4, 1.2, 0.2), "gold")):
            plotter.add_mesh(pv.Sphere(radius=0.6, center=center), color=color, lighting=False)
        plotter.add_mesh(
            pv.Cube(center=(0.2, 2.6, 0.3), x_length=1.2, y_length=0.6, z_length=1.8),
            color="teal",
            lighting=False,
        )
        floor = pv.Plane(center=(0, 0, -0.7), i_size=8, j_size=8, i_resolution=8, j_resolution=8)
        reflectors = [plotter.add_mesh(floor, dynamic_reflection=options)]
    elif name == "concave":
        bowl = pv.Sphere(
            radius=1.5, start_phi=70, end_phi=180, theta_resolution=96, phi_resolution=96
        )
        reflectors = [plotter.add_mesh(bowl.rotate_x(80), dynamic_reflection=options)]
    else:
        reflectors = [
            plotter.add_mesh(sphere.translate((-1.3, 0, 0)), dynamic_reflection=options),
            plotter.add_mesh(sphere.translate((1.3, 0, 0)), dynamic_reflection=options),
        ]
    if roughness > 0.0:
        plotter.remove_all_lights()
        for actor in reflectors:
            prop = actor.GetProperty()
            prop.SetInterpolationToPBR()
            prop.SetMetallic(1.0)
            prop.SetRoughness(float(roughness))
            prop.SetColor(1.0, 1.0, 1.0)
    plotter.camera_position = [(0.6, -4.2, 1.6), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
    if name == "floor":
        plotter.camera_position = [(1.5, -6.5, 2.8), (0.0, 0.5, -0.3), (0.0, 0.0, 1.0)]
    if name == "two":
        plotter.camera_position = [(0.3, -5.5, 1.8), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
    return reflectors


def read_mesh(path: str | Path) -> pv.PolyData:
    """A triangulated surface from a mesh file, through PyVista's readers or else trimesh's.

    Raises
    ------
    FileNotFoundError
        No file at ``path``.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no mesh file at {str(path)!r}")
    try:
        mesh = pv.read(path)
    except (ValueError, OSError, KeyError):
        import trimesh

        loaded = trimesh.load(path, force="mesh")
        mesh = pv.wrap(loaded)
    if isinstance(mesh, pv.MultiBlock):
        mesh = mesh.combine()
    if not isinstance(mesh, pv.PolyData):
        mesh = mesh.extract_surface(algorithm="dataset_surface")
    return mesh.triangulate()


def fitted(mesh: pv.PolyData, size: float = 2.0) -> pv.PolyData:
    """``mesh`` centred at the origin, its largest extent ``size``."""
    mesh = mesh.translate([-c for c in mesh.center], inplace=False)
    extent = max(b - a for a, b in zip(mesh.bounds[0::2], mesh.bounds[1::2], strict=True))
    return mesh.scale(size / extent, inplace=False) if extent > 0 else mesh

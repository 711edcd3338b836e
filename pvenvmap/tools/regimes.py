"""The failure-regime measurements: each method in the scenes where it can break.

Shared by the tests (which hold each regime to its documented bound) and
``benchmarks/regimes.py`` (which prints docs/accuracy.md's stability table).
Each function builds its own off-screen plotter, measures, and closes it.
"""

from __future__ import annotations

import warnings
from typing import TYPE_CHECKING

import numpy as np
import pyvista as pv

from ..diagnostics import ReflectionAccuracyWarning
from ..geometry import camera_rays, cube, spheremap
from ..render import actor_data
from ..truth import ray_mesh
from ..truth import room as room_truth
from . import measure, scenes

if TYPE_CHECKING:
    from numpy.typing import ArrayLike
    from vtkmodules.vtkRenderingCore import vtkActor


ROOM_HALF = 10.0
"""Half the edge of the measuring room's walls."""

ROOM_WINDOW = 160
"""Window edge (pixels) of the room measurements."""


def add_room_mirror(plotter: pv.Plotter, **reflection) -> pv.Actor:
    """The coloured room (:func:`pvenvmap.tools.scenes.add_room`) and a mirror sphere in it.

    Parameters
    ----------
    plotter : pyvista.Plotter
    **reflection
        ``dynamic_reflection`` options over ``{"resolution": 128}``.

    Returns
    -------
    pyvista.Actor
        The mirror.
    """
    plotter.background_color = (0.0, 0.0, 0.0)
    scenes.add_room(plotter, half_size=ROOM_HALF)
    return plotter.add_mesh(
        pv.Sphere(radius=1.0, theta_resolution=90, phi_resolution=90),
        dynamic_reflection={"resolution": 128, **reflection},
    )


def room_match(
    plotter: pv.Plotter,
    reflector: vtkActor,
    image: ArrayLike | None = None,
    *,
    palette: ArrayLike = scenes.WALL_COLORS,
    bounds: ArrayLike | None = None,
    scale=1.0,
):
    """Fraction of the mirror's pixels showing the wall geometry predicts, and the prediction.

    ``image`` defaults to a fresh render; ``bounds`` to the room's walls
    times ``scale``.  A method that follows rays from the surface (``parallax``)
    is judged against the true mirror, the others against the ideal map
    (:func:`pvenvmap.truth.room.match_fraction`).
    """
    if image is None:
        plotter.render()
        image = plotter.screenshot()
    if bounds is None:
        bounds = scenes.room_bounds(ROOM_HALF) * scale
    method = plotter.reflections[reflector].method
    return room_truth.match_fraction(
        image,
        plotter,
        reflector,
        bounds=bounds,
        palette=palette,
        face_size=128,
        from_surface=method.parallax,
    )


def near_object_error(distance_ratio: float, method: str = "spheremap") -> tuple[float, bool]:
    """Wrong pixels against the true mirror with a panel ``distance_ratio`` radii away.

    Returns
    -------
    float
        Fraction of the mirror's pixels that are wrong.
    bool
        Whether a :class:`~pvenvmap.ReflectionAccuracyWarning` was given.
    """
    pl = measure.new_plotter(ROOM_WINDOW)
    try:
        pl.background_color = (0.0, 0.0, 0.0)
        scenes.add_room(pl, half_size=ROOM_HALF)
        panel = pv.Cube(
            center=(distance_ratio + 0.25, 0, 0), x_length=0.5, y_length=1.5, z_length=1.5
        )
        pl.add_mesh(panel, color="white", lighting=False)
        pl.add_mesh(
            pv.Sphere(radius=1.0, theta_resolution=90, phi_resolution=90),
            dynamic_reflection={"method": method, "resolution": 128},
        )
        pl.camera_position = [(3.0, -3.0, 0.5), (0, 0, 0), (0, 0, 1)]
        with warnings.catch_warnings(record=True) as record:
            warnings.simplefilter("always")
            image = pl.screenshot() / 255.0
        summary, _ = measure.error_against_truth(image, pl, mode="surface")
    finally:
        pl.close()
    warned = any(issubclass(w.category, ReflectionAccuracyWarning) for w in record)
    return summary["wrong_fraction"], warned


def concave_bowl_errors(method: str = "spheremap") -> tuple[float, float]:
    """Wrong-pixel fractions of a bowl against the true mirror and the centroid truth."""
    pl = measure.new_plotter(ROOM_WINDOW)
    try:
        scenes.add_room(pl, half_size=ROOM_HALF)
        bowl = pv.Sphere(
            radius=1.5, start_phi=70, end_phi=180, theta_resolution=90, phi_resolution=90
        )
        pl.camera_position = [(0.6, -4.2, 1.6), (0, 0, 0), (0, 0, 1)]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ReflectionAccuracyWarning)
            pl.add_mesh(bowl.rotate_x(80), dynamic_reflection={"resolution": 128, "method": method})
            image = pl.screenshot() / 255.0
        surface, _ = measure.error_against_truth(image, pl, mode="surface")
        centroid, _ = measure.error_against_truth(image, pl, mode="centroid")
    finally:
        pl.close()
    return surface["wrong_fraction"], centroid["wrong_fraction"]


def scaled_room_fraction(scale: float, method: str = "spheremap") -> float:
    """Matching fraction of the room measurement with the whole scene scaled."""
    pl = pv.Plotter(off_screen=True, window_size=(ROOM_WINDOW, ROOM_WINDOW))
    try:
        pl.background_color = (0.0, 0.0, 0.0)
        for actor in scenes.add_room(pl, half_size=ROOM_HALF):
            actor.scale = (scale, scale, scale)
        reflector = pl.add_mesh(
            pv.Sphere(radius=1.0, theta_resolution=90, phi_resolution=90),
            dynamic_reflection={"resolution": 128, "method": method},
        )
        reflector.scale = (scale, scale, scale)
        eye, focus, up = scenes.ROOM_CAMERAS[1]
        pl.camera_position = [tuple(scale * np.array(eye)), focus, up]
        pl.camera.clipping_range = (0.5 * scale, 40 * scale)
        fraction, _ = room_match(pl, reflector, scale=scale)
    finally:
        pl.close()
    return fraction


def non_uniform_fraction(method: str = "spheremap") -> float:
    """Matching fraction of an ellipsoid made by a non-uniform actor scale."""
    pl = pv.Plotter(off_screen=True, window_size=(ROOM_WINDOW, ROOM_WINDOW))
    try:
        reflector = add_room_mirror(pl, method=method)
        reflector.scale = (1.6, 1.0, 0.6)
        pl.camera_position = scenes.ROOM_CAMERAS[1]
        fraction, _ = room_match(pl, reflector)
    finally:
        pl.close()
    return fraction


def seam_errors(
    seam_fix: bool, resolution: int = 32, *, window: int = 200, method: str = "spheremap"
):
    """Colour errors next to cube-face borders and well inside the faces.

    A mirror sphere in a direction-coloured sky (:func:`pvenvmap.tools.scenes.direction_sky`):
    each pixel's error is its colour against the colour of its exact
    reflected direction.

    Returns
    -------
    (n,) float
        Errors of pixels whose lookup lies within a face texel of a border.
    (m,) float
        Errors of pixels more than three texels inside a face.
    """
    pl = pv.Plotter(off_screen=True, window_size=(window, window))
    try:
        pl.add_mesh(scenes.direction_sky(), scalars="rgb", rgb=True, lighting=False)
        reflector = pl.add_mesh(
            pv.Sphere(radius=1.0, theta_resolution=120, phi_resolution=120),
            dynamic_reflection={
                "resolution": resolution,
                "seam_fix": seam_fix,
                "method": method,
            },
        )
        pl.camera_position = [(1.0, 2.0, 3.5), (0, 0, 0), (0, 0, 1)]
        image = pl.screenshot().reshape(-1, 3) / 255.0
        composite, view = actor_data.camera_matrices(pl.renderer)
        origins, dirs = camera_rays.camera_rays(composite, window, window)
        surface = actor_data.world_surface(reflector)
    finally:
        pl.close()
    hits = ray_mesh.first_hits(
        ray_mesh.make_mesh(surface.points, surface.regular_faces),
        origins,
        dirs,
        surface.point_data["Normals"],
    )
    r = spheremap.reflect(dirs[hits.hit], hits.normals[hits.hit])
    error = np.abs(image[hits.hit] - (0.5 + 0.5 * r)).max(axis=1)
    # distance (in face texels) of each looked-up direction from a face border
    eye = r @ view[:3, :3].T
    ab = np.abs(np.stack([cube.face_coordinates(eye, f) for f in cube.face_frames()]))
    face = cube.face_of_direction(eye)
    ab = ab[face, np.arange(len(eye))]
    to_border = (1.0 - ab.max(axis=1)) * resolution / 2
    theta = spheremap.reflection_angle_degrees(eye)
    near_border = (to_border < 1.0) & (theta < 150)
    return error[near_border], error[(to_border > 3) & (theta < 150)]


def true_mirror_error(scene: str, method: str, *, resolution: int = 128, window: int = 160) -> dict:
    """A chart scene's reflection against the true mirror and the ideal map.

    Parameters
    ----------
    scene : str
        One of :data:`pvenvmap.tools.scenes.CHART_SCENES`.
    method : str
        A ``method=`` value (``"auto"`` included).
    resolution : int, default: 128
    window : int, default: 160

    Returns
    -------
    dict
        ``psnr`` and ``wrong_fraction`` against the true mirror (``mode="surface"``),
        ``psnr_centroid`` and ``wrong_fraction_centroid`` against the ideal map,
        and ``method``: the method that drew it (what ``"auto"`` chose).
    """
    pl = measure.new_plotter(window)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ReflectionAccuracyWarning)
            reflectors = scenes.add_chart_scene(
                pl, scene, {"method": method, "resolution": resolution}
            )
            image = pl.screenshot() / 255.0
        surface, _ = measure.error_against_truth(image, pl, mode="surface")
        centroid, _ = measure.error_against_truth(image, pl, mode="centroid")
        drawn = pl.reflections[reflectors[0]].method.name
    finally:
        pl.close()
    return {
        "psnr": surface["psnr"],
        "wrong_fraction": surface["wrong_fraction"],
        "psnr_centroid": centroid["psnr"],
        "wrong_fraction_centroid": centroid["wrong_fraction"],
        "method": drawn,
    }


PLANAR_WINDOW = (240, 180)
PLANAR_CAMERA = ((6.0, -7.0, 4.0), (0.0, 0.0, 0.5), (0.0, 0.0, 1.0))


def _planar_objects():
    """Unlit objects above the plane z = 0 of the mirror's frame, and one below it."""
    above = [
        (pv.Cube(center=(1.0, 0.5, 1.0), x_length=1.0, y_length=1.5, z_length=2.0), "red"),
        (pv.Sphere(radius=0.8, center=(-1.5, 1.0, 0.9)), "lime"),
        (pv.Cone(center=(0.5, -2.0, 1.2), direction=(0, 0, 1), height=2.0, radius=0.6), "blue"),
    ]
    below = [(pv.Sphere(radius=1.0, center=(0.0, 0.0, -1.6)), "yellow")]
    return above, below


def _planar_render(mesh, matrix, reflect, camera, mode: str, method: str, parallel: bool = False):
    pl = pv.Plotter(off_screen=True, window_size=PLANAR_WINDOW)
    try:
        pl.background_color = (0.1, 0.2, 0.3) if mode != "mask" else (0.0, 0.0, 0.0)
        above, below = _planar_objects()
        for part, color in above:
            shown = "black" if mode == "mask" else color
            pl.add_mesh(part, color=shown, lighting=False).user_matrix = matrix
            if mode == "truth":
                pl.add_mesh(part, color=color, lighting=False).user_matrix = reflect @ matrix
        for part, color in below:
            if mode == "mirror":  # behind the mirror: must not leak into the reflection
                pl.add_mesh(part, color=color, lighting=False).user_matrix = matrix
        if mode == "mirror":
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", ReflectionAccuracyWarning)
                actor = pl.add_mesh(mesh, dynamic_reflection={"method": method})
        else:
            actor = pl.add_mesh(mesh, color="white", lighting=False)
            actor.visibility = mode != "truth"
        actor.user_matrix = matrix
        pl.camera_position = [tuple(c) for c in camera]
        if parallel:
            pl.enable_parallel_projection()
        pl.reset_camera_clipping_range()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ReflectionAccuracyWarning)  # measured on purpose
            pl.render()
            image = pl.screenshot()
        drawn = pl.reflections[actor].method.name if mode == "mirror" else None
    finally:
        pl.close()
    return image, drawn


def planar_mirror_error(
    mesh: pv.PolyData,
    matrix: ArrayLike | None = None,
    *,
    camera=PLANAR_CAMERA,
    method: str = "planar",
    parallel: bool = False,
) -> dict:
    """A flat mirror's pixels against the scene's mirror image rendered directly.

    Three unlit objects stand on the mirror's side of its plane and one
    behind it (it must not show).  The truth draws the objects a second
    time, reflected through the plane, with the mirror itself hidden; the
    mirror's own visible pixels (less two pixels at its edges) are judged.

    Parameters
    ----------
    mesh : pyvista.PolyData
        A flat mesh whose plane, before ``matrix``, is z = 0 with normal +z.
    matrix : (4, 4) float, optional
        The mirror's and the objects' transform (identity by default).
    camera : camera position, default: :data:`PLANAR_CAMERA`
    method : str, default: "planar"
    parallel : bool, default: False
        Render with a parallel (orthographic) projection.

    Returns
    -------
    dict
        ``psnr``, ``wrong_fraction``, ``pixels`` (judged) and ``method``.
    """
    from scipy import ndimage

    from ..geometry import mirror
    from ..truth import metrics

    matrix = np.eye(4) if matrix is None else np.asarray(matrix, dtype=float)
    reflect = mirror.reflection_matrix(matrix[:3, 3], matrix[:3, :3] @ [0.0, 0.0, 1.0])
    shown, drawn = _planar_render(mesh.copy(), matrix, reflect, camera, "mirror", method, parallel)
    truth, _ = _planar_render(mesh.copy(), matrix, reflect, camera, "truth", method, parallel)
    mask, _ = _planar_render(mesh.copy(), matrix, reflect, camera, "mask", method, parallel)
    judged = ndimage.binary_erosion(mask.min(axis=2) > 250, iterations=2)
    a, b = shown[judged] / 255.0, truth[judged] / 255.0
    return {
        "psnr": metrics.psnr(a, b),
        "wrong_fraction": metrics.wrong_fraction(a, b),
        "pixels": int(judged.sum()),
        "truth_contrast": float(b.std()),
        "method": drawn,
    }

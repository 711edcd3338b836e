"""What a mirror in a room of coloured walls must show (numpy + trimesh).

The analytic check behind the rendering tests: trace each pixel's ray to the
reflector, reflect it about the interpolated normal, and find the wall the
reflected direction meets when followed from the reflector's centroid (what
an ideal environment map shows) or from the surface point (a true mirror).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from ..geometry import camera_rays, spheremap
from . import ray_mesh

if TYPE_CHECKING:
    import pyvista as pv
    from numpy.typing import ArrayLike
    from vtkmodules.vtkRenderingCore import vtkActor


class RoomPrediction(NamedTuple):
    """Per-pixel prediction, row-major from the top-left pixel.

    Attributes
    ----------
    reflector : (n,) bool
        The pixel's ray hits the reflector.
    wall : (n,) int
        Wall the reflection shows (-1 off the reflector).
    wall_from_surface : (n,) int
        Wall a true mirror shows (parallax included).
    reflection_eye : (n, 3) float
        Eye-space reflected direction.
    edge_margin : (n,) float
        Angle (radians, seen from the centroid) from the reflected
        direction's wall point to the nearest wall edge.
    """

    reflector: np.ndarray
    wall: np.ndarray
    wall_from_surface: np.ndarray
    reflection_eye: np.ndarray
    edge_margin: np.ndarray


def predict(
    composite: ArrayLike,
    view: ArrayLike,
    width: int,
    height: int,
    *,
    vertices: ArrayLike,
    faces: ArrayLike,
    normals: ArrayLike,
    centroid: ArrayLike,
    bounds: ArrayLike,
) -> RoomPrediction:
    """Predict the walls a mirror reflector shows.

    Parameters
    ----------
    composite, view : (4, 4) float
        Camera matrices (:func:`pvenvmap.render.actor_data.camera_matrices`).
    width, height : int
    vertices : (v, 3) float
    faces : (f, 3) int
    normals : (v, 3) float
        World-space reflector surface and its point normals.
    centroid : (3,) float
    bounds : (6,) float
        The room's walls.

    Returns
    -------
    RoomPrediction
    """
    origins, directions = camera_rays.camera_rays(composite, width, height)
    mesh = ray_mesh.make_mesh(vertices, faces)
    hits = ray_mesh.first_hits(mesh, origins, directions, normals)
    n = len(origins)
    wall = np.full(n, -1)
    wall_surface = np.full(n, -1)
    reflection_eye = np.full((n, 3), np.nan)
    margin = np.zeros(n)
    if hits.hit.any():
        r = spheremap.reflect(directions[hits.hit], hits.normals[hits.hit])
        c = np.repeat(np.asarray(centroid, float)[None], len(r), axis=0)
        w, t = camera_rays.ray_box_exit(c, r, bounds)
        wall[hits.hit] = w
        wall_surface[hits.hit] = camera_rays.ray_box_exit(hits.points[hits.hit], r, bounds)[0]
        reflection_eye[hits.hit] = r @ np.asarray(view, float)[:3, :3].T
        exit_points = c + r * t[:, None]
        b = np.asarray(bounds, float).reshape(3, 2)
        axis = w // 2
        gaps = np.minimum(exit_points - b[:, 0], b[:, 1] - exit_points)
        gaps[np.arange(len(r)), axis] = np.inf
        margin[hits.hit] = np.min(gaps, axis=1) / t
    return RoomPrediction(hits.hit, wall, wall_surface, reflection_eye, margin)


def classify(image: ArrayLike, palette: ArrayLike) -> np.ndarray:
    """Index of the nearest palette colour for each pixel.

    Parameters
    ----------
    image : (h, w, 3) uint8
    palette : (k, 3) float
        Colours in [0, 1].

    Returns
    -------
    (h * w,) int
    """
    pixels = np.asarray(image, dtype=float).reshape(-1, 3) / 255.0
    colors = np.asarray(palette, dtype=float)
    return np.argmin(((pixels[:, None, :] - colors[None]) ** 2).sum(-1), axis=1)


def match_fraction(
    image: ArrayLike,
    plotter: pv.Plotter,
    reflector: vtkActor,
    *,
    bounds: ArrayLike,
    palette: ArrayLike,
    face_size: int,
    max_angle: float = 170.0,
    from_surface: bool = False,
) -> tuple[float, RoomPrediction]:
    """Fraction of a rendered mirror's pixels that show the wall :func:`predict` expects.

    Pixels near the reflector's silhouette, within about 1.5 face texels of
    a wall edge (filtering blends the two walls there) and past
    ``max_angle`` from the view axis (the sphere map's singular rim) are
    left out.

    Parameters
    ----------
    image : (h, w, 3) uint8
        The plotter's screenshot.
    plotter : pyvista.Plotter
    reflector : pyvista.Actor
    bounds : (6,) float
        The room's walls.
    palette : sequence of (3,) float
        The walls' colours, in wall order.
    face_size : int
        The capture resolution (the filter margin is in its texels).
    max_angle : float, default: 170.0
        Degrees from the view axis beyond which pixels are not judged.
    from_surface : bool, default: False
        Judge against the true mirror (each ray followed from the surface
        point) rather than the ideal environment map (from the centroid).

    Returns
    -------
    float
    RoomPrediction

    Raises
    ------
    AssertionError
        Too few pixels (500) are left to judge: the mirror is barely in view.
    """
    from scipy import ndimage

    from ..render import actor_data

    height, width = image.shape[:2]
    composite, view = actor_data.camera_matrices(plotter.renderer)
    surface = actor_data.world_surface(reflector)
    centroid = np.array(reflector.GetBounds()).reshape(3, 2).mean(axis=1)
    pred = predict(
        composite,
        view,
        width,
        height,
        vertices=surface.points,
        faces=surface.regular_faces,
        normals=surface.point_data["Normals"],
        centroid=centroid,
        bounds=bounds,
    )
    inner = ndimage.binary_erosion(pred.reflector.reshape(height, width), iterations=2).ravel()
    texel = (np.pi / 2) / face_size
    theta = spheremap.reflection_angle_degrees(np.nan_to_num(pred.reflection_eye, nan=1.0))
    considered = inner & (pred.edge_margin > 1.5 * texel) & (theta < max_angle)
    shown = classify(image, palette)
    assert considered.sum() > 500, "too few reflector pixels to judge"
    expected = pred.wall_from_surface if from_surface else pred.wall
    return float(np.mean(shown[considered] == expected[considered])), pred

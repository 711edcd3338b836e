"""What a mirror in a room of coloured walls must show (pure numpy + trimesh).

The analytic check behind the rendering tests: trace each pixel's ray to the
reflector, reflect it about the interpolated normal, and find the wall the
reflected direction meets when followed from the reflector's centroid (what
an ideal environment map shows) or from the surface point (a true mirror).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import raycast, rays, spheremap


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
    composite, view, width: int, height: int, *, vertices, faces, normals, centroid, bounds
) -> RoomPrediction:
    """Predict the walls a mirror reflector shows.

    Parameters
    ----------
    composite, view : (4, 4) float
        Camera matrices (:func:`pvenvmap.vtkutil.camera_matrices`).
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
    origins, directions = rays.camera_rays(composite, width, height)
    mesh = raycast.make_mesh(vertices, faces)
    hits = raycast.first_hits(mesh, origins, directions, normals)
    n = len(origins)
    wall = np.full(n, -1)
    wall_surface = np.full(n, -1)
    reflection_eye = np.full((n, 3), np.nan)
    margin = np.zeros(n)
    if hits.hit.any():
        r = spheremap.reflect(directions[hits.hit], hits.normals[hits.hit])
        c = np.repeat(np.asarray(centroid, float)[None], len(r), axis=0)
        w, t = rays.ray_box_exit(c, r, bounds)
        wall[hits.hit] = w
        wall_surface[hits.hit] = rays.ray_box_exit(hits.points[hits.hit], r, bounds)[0]
        reflection_eye[hits.hit] = r @ np.asarray(view, float)[:3, :3].T
        exit_points = c + r * t[:, None]
        b = np.asarray(bounds, float).reshape(3, 2)
        axis = w // 2
        gaps = np.minimum(exit_points - b[:, 0], b[:, 1] - exit_points)
        gaps[np.arange(len(r)), axis] = np.inf
        margin[hits.hit] = np.min(gaps, axis=1) / t
    return RoomPrediction(hits.hit, wall, wall_surface, reflection_eye, margin)


def classify(image, palette) -> np.ndarray:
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

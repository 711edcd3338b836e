"""A flat mirror's geometry: its plane, the mirrored view, the clipped frustum (pure numpy).

A planar mirror is exact: the scene seen in it is the scene rendered from
the camera reflected through the mirror's plane.  With the reflection as the
camera's model transform, a point on the plane lands on the same pixel in
both views, so the mirror looks its texel up at its own screen position.
Three pieces make that render right and cheap:

- :func:`fit_plane` finds the plane (and says how flat the mesh is);
- :func:`reflection_matrix` mirrors world space through it;
- :func:`crop_projection` narrows the projection to the mirror's footprint on
  screen, and :func:`oblique_near_plane` moves the near plane onto the
  mirror (Lengyel 2005, "Oblique view frustum depth projection and
  clipping"), so nothing behind the mirror leaks into the reflection.

Matrices are (4, 4) float acting on column vectors, as VTK's.

Examples
--------
>>> import numpy as np
>>> from pvenvmap.geometry import mirror
>>> floor = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], float)
>>> center, normal, deviation = mirror.fit_plane(floor)
>>> np.abs(normal).round(6).tolist(), deviation
([0.0, 0.0, 1.0], 0.0)
>>> R = mirror.reflection_matrix(center, (0, 0, 1))
>>> (R @ [2.0, 3.0, 5.0, 1.0]).tolist()  # mirrored through z = 0
[2.0, 3.0, -5.0, 1.0]
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


FLAT_TOLERANCE = 1e-5
"""A mesh is flat when no point leaves its best plane by more than this
fraction of its extent (single-precision points of a plane are well inside)."""


def fit_plane(points: ArrayLike) -> tuple[np.ndarray, np.ndarray, float]:
    """Least-squares plane of a point set.

    Parameters
    ----------
    points : (n, 3) float

    Returns
    -------
    center : (3,) float
        The points' mean.
    normal : (3,) float
        Unit normal (its sign is arbitrary: see :func:`orient_normal`).
    deviation : float
        Largest distance of a point from the plane, over the points' extent
        (0 for a flat set; compare with :data:`FLAT_TOLERANCE`).
    """
    p = np.asarray(points, dtype=float).reshape(-1, 3)
    if len(p) < 3:
        raise ValueError(f"a plane needs at least 3 points, got {len(p)}")
    center = p.mean(axis=0)
    centred = p - center
    # The 3x3 scatter's eigenvectors are the SVD's right singular vectors, at a fraction
    # of an (n, 3) SVD's cost (a million points: 10 ms against 65, on every deformation).
    variances, axes = np.linalg.eigh(centred.T @ centred)
    singular = np.sqrt(np.clip(variances[::-1], 0.0, None))
    normal = axes[:, 0]
    extent = float(np.linalg.norm(p.max(axis=0) - p.min(axis=0)))
    if extent == 0.0 or singular[1] <= 1e-6 * max(singular[0], 1e-300):
        raise ValueError("the points are collinear or coincident: they span no plane")
    deviation = float(np.max(np.abs(centred @ normal))) / extent
    return center, normal / np.linalg.norm(normal), deviation


def orient_normal(normal: ArrayLike, normals: ArrayLike) -> np.ndarray:
    """``normal`` turned to agree with the mean of a mesh's ``(n, 3)`` normals."""
    n = np.asarray(normal, dtype=float)
    mean = np.asarray(normals, dtype=float).reshape(-1, 3).sum(axis=0)
    return -n if float(mean @ n) < 0 else n


def reflection_matrix(center: ArrayLike, normal: ArrayLike) -> np.ndarray:
    """(4, 4) reflection through the plane at ``center`` with unit ``normal``.

    ``x -> x - 2 ((x - c) . n) n``; its own inverse, determinant -1.
    """
    n = np.asarray(normal, dtype=float)
    n = n / np.linalg.norm(n)
    c = np.asarray(center, dtype=float)
    m = np.eye(4)
    m[:3, :3] -= 2.0 * np.outer(n, n)
    m[:3, 3] = 2.0 * float(c @ n) * n
    return m


def crop_projection(projection: ArrayLike, rect: ArrayLike) -> np.ndarray:
    """The projection narrowed to ``rect`` of its normalised device square.

    Parameters
    ----------
    projection : (4, 4) float
    rect : (4,) float
        ``(x0, x1, y0, y1)`` in normalised device coordinates, within [-1, 1].

    Returns
    -------
    (4, 4) float
        Maps what ``projection`` put in ``rect`` onto the whole of [-1, 1]^2;
        depth is unchanged.
    """
    x0, x1, y0, y1 = (float(v) for v in rect)
    if not (x1 > x0 and y1 > y0):
        raise ValueError(f"an empty rectangle: {rect}")
    crop = np.eye(4)
    crop[0, 0], crop[0, 3] = 2.0 / (x1 - x0), -(x1 + x0) / (x1 - x0)
    crop[1, 1], crop[1, 3] = 2.0 / (y1 - y0), -(y1 + y0) / (y1 - y0)
    return crop @ np.asarray(projection, dtype=float)


def oblique_near_plane(projection: ArrayLike, plane_eye: ArrayLike) -> np.ndarray:
    """Replace a projection's near plane with a plane in eye space.

    Parameters
    ----------
    projection : (4, 4) float
        An OpenGL-style perspective or orthographic projection (eye looks along -z): the
        frustum's far corner is solved for in clip space with w = 1, which holds for both.
    plane_eye : (4,) float
        ``(a, b, c, d)``: points with ``a x + b y + c z + d >= 0`` are kept;
        the eye must be on the other side (``d < 0``).

    Returns
    -------
    (4, 4) float
        The same x, y and w rows; depth 0 (NDC -1) on the plane and far
        points still in front of the far plane (Lengyel 2005).
    """
    p = np.array(projection, dtype=float)
    c = np.asarray(plane_eye, dtype=float)
    if c[3] >= 0:
        raise ValueError("the eye must be on the clipped side of the plane (d < 0)")
    # the frustum corner opposite the plane, in eye space
    q = np.linalg.solve(p, [np.sign(c[0]), np.sign(c[1]), 1.0, 1.0])
    scaled = c * (2.0 / float(c @ q))
    p[2] = scaled - p[3]
    return p


def footprint(
    points_world: ArrayLike, world_to_clip: ArrayLike
) -> tuple[float, float, float, float] | None:
    """The normalised-device rectangle a point set covers on screen.

    Parameters
    ----------
    points_world : (n, 3) float
    world_to_clip : (4, 4) float
        Projection times view.

    Returns
    -------
    tuple of float or None
        ``(x0, x1, y0, y1)`` clamped to [-1, 1]; the whole square when a
        point is behind the eye (the footprint is then unbounded); ``None``
        when the points are all off screen.
    """
    p = np.asarray(points_world, dtype=float).reshape(-1, 3)
    clip = np.c_[p, np.ones(len(p))] @ np.asarray(world_to_clip, dtype=float).T
    w = clip[:, 3]
    if np.any(w <= 1e-12):
        return (-1.0, 1.0, -1.0, 1.0)
    ndc = clip[:, :2] / w[:, None]
    lo, hi = np.clip(ndc.min(axis=0), -1, 1), np.clip(ndc.max(axis=0), -1, 1)
    if np.any(hi <= lo):
        return None
    return (float(lo[0]), float(hi[0]), float(lo[1]), float(hi[1]))

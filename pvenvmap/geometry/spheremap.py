"""Sphere-map coordinates and the seed's disc mesh (pure numpy, no VTK).

The sphere map follows the ``GL_SPHERE_MAP`` convention.  For an eye-space
reflection ``r`` (+z towards the viewer)::

    m = 2 * sqrt(rx**2 + ry**2 + (rz + 1)**2)
    s = rx / m + 1/2,   t = ry / m + 1/2

so a direction at angle ``theta`` from +z lands at disc radius
``sin(theta / 2)`` (1 is the rim).  The disc mesh renders the 2x3 cube-face
atlas into that layout: a meshed cube, inflated onto the unit sphere, each
vertex moved to the disc position of its direction.  The back face (which
looks away from the viewer) is meshed in rings around its centre so that its
centre, the map's singular direction, unwraps onto the whole rim and no
triangle spans the disc.

Examples
--------
>>> import numpy as np
>>> from pvenvmap.geometry import spheremap
>>> spheremap.direction_to_spheremap([[0.0, 0.0, 1.0]])
array([[0.5, 0.5]])
>>> spheremap.direction_to_spheremap([[1.0, 0.0, 0.0]])  # 90 degrees: radius sin(45)
array([[0.85355339, 0.5       ]])
>>> mesh = spheremap.disc_mesh(subdivisions=8, scale=1.0)
>>> round(float(np.max(np.linalg.norm(mesh.points[:, :2], axis=1))), 2)  # the skirt
1.08
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from . import cube

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


# Radius of the skirt outside the rim: pixels just outside the disc get the
# colour of the singular direction instead of the background, so bilinear
# lookups at grazing angles never blend in a colour that is not there.
SKIRT_RADIUS = 1.08

# Measured interpolation error of the disc mesh (degrees, worst case below
# 150 degrees from the view axis) at 32 subdivisions; it falls as 1/n^2.
ERROR_AT_32_DEGREES = 0.23


def reflect(incident: ArrayLike, normals: ArrayLike) -> np.ndarray:
    """Mirror reflection of incident directions.

    Parameters
    ----------
    incident : (n, 3) float
        Directions travelling towards the surface (need not be unit).
    normals : (n, 3) float
        Surface normals (normalised here).

    Returns
    -------
    (n, 3) float
        ``i - 2 (n . i) n`` for unit ``i``; unit length.
    """
    i = np.atleast_2d(np.asarray(incident, dtype=float))
    n = np.atleast_2d(np.asarray(normals, dtype=float))
    i = i / np.linalg.norm(i, axis=1, keepdims=True)
    n = n / np.linalg.norm(n, axis=1, keepdims=True)
    return i - 2.0 * np.sum(i * n, axis=1, keepdims=True) * n


def direction_to_disc(directions: ArrayLike) -> np.ndarray:
    """Disc position of each eye-space direction.

    Parameters
    ----------
    directions : (n, 3) float
        Need not be unit length.

    Returns
    -------
    (n, 2) float
        Point in the unit disc, radius ``sin(theta / 2)``.  The direction
        exactly opposite the viewer (``-z``) has no single position; it is
        returned on the rim at angle 0.
    """
    d = np.atleast_2d(np.asarray(directions, dtype=float))
    d = d / np.linalg.norm(d, axis=1, keepdims=True)
    denominator = np.sqrt(np.maximum(2.0 * (1.0 + d[:, 2]), 0.0))
    out = np.empty((len(d), 2))
    singular = denominator < 1e-12
    out[~singular] = d[~singular, :2] / denominator[~singular, None]
    out[singular] = (1.0, 0.0)
    return out


def direction_to_spheremap(directions: ArrayLike) -> np.ndarray:
    """``GL_SPHERE_MAP`` texture coordinates.

    Parameters
    ----------
    directions : (n, 3) float
        Eye-space reflection vectors.

    Returns
    -------
    (n, 2) float
        ``(s, t)`` in [0, 1].
    """
    return 0.5 + 0.5 * direction_to_disc(directions)


def spheremap_to_direction(st: ArrayLike) -> np.ndarray:
    """Inverse of :func:`direction_to_spheremap`.

    Parameters
    ----------
    st : (n, 2) float
        Points inside the disc ``(s - 1/2)**2 + (t - 1/2)**2 <= 1/4``.

    Returns
    -------
    (n, 3) float
        Unit eye-space directions.
    """
    p = 2.0 * np.atleast_2d(np.asarray(st, dtype=float)) - 1.0
    rho2 = np.sum(p * p, axis=1)
    if np.any(rho2 > 1.0 + 1e-9):
        raise ValueError("sphere-map coordinates outside the disc have no direction")
    rho2 = np.minimum(rho2, 1.0)
    # rho = sin(theta/2) -> cos(theta) = 1 - 2 rho^2, sin(theta) = 2 rho cos(theta/2)
    z = 1.0 - 2.0 * rho2
    lateral = 2.0 * np.sqrt(1.0 - rho2)
    return np.column_stack([p[:, 0] * lateral, p[:, 1] * lateral, z])


def reflection_angle_degrees(directions: ArrayLike) -> np.ndarray:
    """Angle (degrees) of each eye-space direction from the view axis (+z)."""
    d = np.atleast_2d(np.asarray(directions, dtype=float))
    d = d / np.linalg.norm(d, axis=1, keepdims=True)
    return np.degrees(np.arccos(np.clip(d[:, 2], -1.0, 1.0)))


class DiscMesh(NamedTuple):
    """The stage-2 remapping mesh.

    Attributes
    ----------
    points : (n, 3) float
        Disc positions (z = 0); the rim is radius 1, the skirt beyond it.
    tcoords : (n, 2) float
        Atlas texture coordinates.
    triangles : (m, 3) int
    directions : (n, 3) float
        Unit eye-space direction each vertex samples.
    face : (n,) int
        Atlas slot each vertex samples.
    """

    points: np.ndarray
    tcoords: np.ndarray
    triangles: np.ndarray
    directions: np.ndarray
    face: np.ndarray


def _grid_face(frame: cube.FaceFrame, n: int):
    a, b = np.meshgrid(np.linspace(-1.0, 1.0, n + 1), np.linspace(-1.0, 1.0, n + 1))
    a, b = a.ravel(), b.ravel()
    d = frame.forward + a[:, None] * frame.right + b[:, None] * frame.up
    idx = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    quads = np.column_stack(
        [idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, 1:].ravel(), idx[1:, :-1].ravel()]
    )
    return d, np.column_stack([a, b]), quads


def _square_boundary(n: int) -> np.ndarray:
    """(4n, 2) points around the square [-1, 1]^2, counter-clockwise."""
    t = np.linspace(-1.0, 1.0, n + 1)[:-1]
    one = np.ones_like(t)
    return np.concatenate(
        [
            np.column_stack([t, -one]),
            np.column_stack([one, t]),
            np.column_stack([-t, one]),
            np.column_stack([-one, -t]),
        ]
    )


def _polar_face(frame: cube.FaceFrame, n: int, rings: int):
    boundary = _square_boundary(n)
    sectors = len(boundary)
    # Rings crowd towards the centre, where the flattening stretches most.
    lam = (np.arange(rings + 1) / rings) ** 2
    ab = (lam[:, None, None] * boundary[None, :, :]).reshape(-1, 2)
    d = frame.forward + ab[:, :1] * frame.right + ab[:, 1:] * frame.up
    idx = np.arange((rings + 1) * sectors).reshape(rings + 1, sectors)
    nxt = np.roll(idx, -1, axis=1)
    quads = np.column_stack([idx[:-1].ravel(), nxt[:-1].ravel(), nxt[1:].ravel(), idx[1:].ravel()])
    return d, ab, quads, boundary


def signed_areas(points_2d, triangles: ArrayLike) -> np.ndarray:
    """Signed area of each triangle (positive when counter-clockwise).

    Parameters
    ----------
    points_2d : (n, 2) float
    triangles : (m, 3) int

    Returns
    -------
    (m,) float
    """
    p = np.asarray(points_2d, dtype=float)
    t = np.asarray(triangles)
    a = p[t[:, 1]] - p[t[:, 0]]
    b = p[t[:, 2]] - p[t[:, 0]]
    return 0.5 * (a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])


def disc_mesh(*, subdivisions: int = 16, scale: float = 1.0, rings: int | None = None) -> DiscMesh:
    """Generate the disc mesh that remaps the atlas into a sphere map.

    Parameters
    ----------
    subdivisions : int, default: 16
        Quads along each cube-face edge.
    scale : float, default: 1.0
        ``tan(fov / 2)`` of the captured faces (:func:`pvenvmap.geometry.cube.fov_scale`);
        texture coordinates are compensated for it.
    rings : int, optional
        Rings around the back face's centre; defaults to ``subdivisions``
        (more rings change the error by under 0.01 degrees: it is set by
        the ``4 * subdivisions`` sectors around the rim).

    Returns
    -------
    DiscMesh
    """
    if int(subdivisions) != subdivisions or subdivisions < 1:
        raise ValueError(f"subdivisions must be a positive integer, got {subdivisions!r}")
    if scale < 1.0:
        raise ValueError(f"scale must be >= 1 (a widened field of view), got {scale!r}")
    n = int(subdivisions)
    rings = n if rings is None else int(rings)
    if rings < 1:
        raise ValueError(f"rings must be a positive integer, got {rings!r}")

    frames = cube.face_frames()
    back = cube.FACE_NAMES.index("back")
    points, tcoords, dirs, faces, tris = [], [], [], [], []
    offset = 0

    def emit(face_index: ArrayLike, d, ab, quads: ArrayLike, disc=None):
        nonlocal offset
        unit = d / np.linalg.norm(d, axis=1, keepdims=True)
        xy = direction_to_disc(unit) if disc is None else disc
        points.append(np.column_stack([xy, np.zeros(len(xy))]))
        tcoords.append(cube.atlas_coordinates(np.full(len(d), face_index), ab, scale))
        dirs.append(unit)
        faces.append(np.full(len(d), face_index))
        q = quads + offset
        tris.append(np.concatenate([q[:, [0, 1, 2]], q[:, [0, 2, 3]]]))
        offset += len(d)

    for i, frame in enumerate(frames):
        if i == back:
            continue
        emit(i, *_grid_face(frame, n))

    d, ab, quads, boundary = _polar_face(frames[back], n, rings)
    unit = d / np.linalg.norm(d, axis=1, keepdims=True)
    disc = direction_to_disc(unit)
    sectors = len(boundary)
    # The centre ring is one copy of the singular direction per sector, each
    # placed on the rim where its sector meets it.
    boundary_dirs = frames[back].forward + boundary[:, :1] * frames[back].right
    boundary_dirs = boundary_dirs + boundary[:, 1:] * frames[back].up
    rim_angle = np.arctan2(boundary_dirs[:, 1], boundary_dirs[:, 0])
    rim = np.column_stack([np.cos(rim_angle), np.sin(rim_angle)])
    disc[:sectors] = rim
    emit(back, d, ab, quads, disc)

    # Skirt: a ring outside the rim sampling the singular direction.
    centre = np.repeat(frames[back].forward[None, :], sectors, axis=0)
    skirt_idx = np.arange(2 * sectors).reshape(2, sectors)
    nxt = np.roll(skirt_idx, -1, axis=1)
    skirt_quads = np.column_stack([skirt_idx[0], nxt[0], nxt[1], skirt_idx[1]])
    emit(
        back,
        np.concatenate([centre, centre]),
        np.zeros((2 * sectors, 2)),
        skirt_quads,
        np.concatenate([rim, SKIRT_RADIUS * rim]),
    )

    points = np.concatenate(points)
    triangles = np.concatenate(tris).astype(np.int64)
    # Flattening mirrors some faces; make every triangle counter-clockwise
    # seen from +z so the mesh is a consistent, fold-free cover of the disc.
    flip = signed_areas(points[:, :2], triangles) < 0
    triangles[flip] = triangles[flip][:, ::-1]
    return DiscMesh(
        points,
        np.concatenate(tcoords),
        triangles,
        np.concatenate(dirs),
        np.concatenate(faces),
    )

"""Where a reflector's own shape defeats an environment map (pure numpy, no VTK).

An environment map is captured with the reflector hidden, so a surface that
can see itself (a bowl, a torus's inner side) cannot show its own
reflection; objects near the reflector show without parallax.  The
thresholds come from the failure-regime study (docs/accuracy.md); the
warnings that use them are in :mod:`pvenvmap.diagnostics`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


NEAR_RATIO = 2.0
"""An object whose surface comes within this many reflector radii of the
centroid shows with a visible parallax error.  Measured (docs/accuracy.md):
13% wrong pixels at 1.5 radii, 7% at 3, against a 5% floor at 8 radii."""


CONCAVE_FRACTION = 0.02
"""A reflector whose sampled mirror rays hit itself more often than this is
reported as concave."""

ENCLOSED_FRACTION = 0.9
"""A side of an open surface whose mirror rays almost all hit the surface
again is an inside that no camera outside can see (a sphere with a hole, a
scanned model open at its base); it is left out of the concavity check."""


def even_sample(count: int, at_most: int) -> np.ndarray:
    """(k,) int: ``min(count, at_most)`` indices spread evenly over ``range(count)``, its
    first and last among them (deterministic, so that a sample taken twice is the same).

    Examples
    --------
    >>> from pvenvmap.geometry.shape import even_sample
    >>> even_sample(10, 4).tolist(), even_sample(3, 8).tolist()
    ([0, 3, 6, 9], [0, 1, 2])
    """
    return np.linspace(0, count - 1, min(count, at_most)).astype(int)


CENTRE_RAYS = 64
"""Rays cast from a reflector's centre to tell whether its surface shuts the centre in."""

CENTRE_ENCLOSED_FRACTION = 0.95
"""The centre is shut in when at least this fraction of :data:`CENTRE_RAYS` meet the
surface.  Measured (400 rays): the bundled airplane from inside its fuselage 1.0 (its
mesh is open where the wings join, and the 14 axis and diagonal rays once used lost one
through that seam); a box without one face 0.83, a bowl 0.76, an open cylinder 0.71, a
torus 0.5."""


def sphere_directions(count: int) -> np.ndarray:
    """(count, 3) float: unit vectors spread evenly over the sphere (a Fibonacci spiral),
    none along an axis, so that a mesh's axis-aligned seams do not decide a test.

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.shape import sphere_directions
    >>> d = sphere_directions(64)
    >>> d.shape, bool(np.allclose(np.linalg.norm(d, axis=1), 1.0))
    ((64, 3), True)
    >>> bool(np.abs(d.mean(axis=0)).max() < 0.02)  # balanced
    True
    """
    k = np.arange(int(count)) + 0.5
    polar = np.arccos(1.0 - 2.0 * k / count)
    azimuth = np.pi * (1.0 + np.sqrt(5.0)) * k
    return np.column_stack(
        [np.cos(azimuth) * np.sin(polar), np.sin(azimuth) * np.sin(polar), np.cos(polar)]
    )


def bounds_distance(point: ArrayLike, bounds: ArrayLike | None) -> float:
    """Distance from ``point`` to an axis-aligned box (0 inside; inf if empty or ``None``:
    a prop without bounds, such as a skybox, is infinitely far)."""
    if bounds is None:
        return np.inf
    c = np.asarray(point, dtype=float)
    lo, hi = np.array(bounds[0::2], float), np.array(bounds[1::2], float)
    if not np.all(np.isfinite(lo)) or np.any(lo > hi):
        return np.inf
    return float(np.linalg.norm(np.clip(c, lo, hi) - c))


def self_visibility(
    vertices: ArrayLike,
    normals: ArrayLike,
    *,
    closed: bool,
    cast,
    samples: int = 400,
    seed: int = 0,
) -> float:
    """Fraction of mirror rays off the surface that hit the surface again.

    A convex reflector scores 0; a concave one (a bowl, a torus's inner
    side) sees itself, which an environment map captured with the reflector
    hidden cannot show.

    Parameters
    ----------
    vertices : (v, 3) float
    normals : (v, 3) float
        Outward normals.
    closed : bool
        A closed surface is seen from outside only; an open shell (a bowl)
        from both sides, so rays leave along both.
    cast : callable
        ``cast(origins, directions) -> (n,) bool``: whether each ray hits the
        surface (the renderer passes VTK's cell locator,
        :func:`pvenvmap.render.actor_data.ray_caster`).
    samples : int, default: 400
        Vertices sampled.
    seed : int, default: 0
        Varies the tilts of the rays about the normals.

    Returns
    -------
    float
    """
    vertices = np.asarray(vertices, float)
    normals = np.asarray(normals, float)
    if len(vertices) == 0:
        return 0.0
    # Evenly spaced vertices and a fixed hash for the tilts: deterministic, and
    # numpy.random's import stays off the first frame (docs/performance.md).
    pick = even_sample(len(vertices), samples)
    n, pick = _unit_rows(normals[pick], pick)  # degenerate triangles leave zero normals
    if len(pick) == 0:
        return 0.0
    scale = float(np.linalg.norm(vertices.max(axis=0) - vertices.min(axis=0)))
    fractions = []
    for sign in (1.0,) if closed else (1.0, -1.0):
        origins = vertices[pick] + sign * n * 1e-4 * scale
        directions = sign * n
        # cast along directions spread around the normal, as reflections are
        k = np.arange(directions.size, dtype=float).reshape(directions.shape) + seed + sign
        tilt = (np.modf(np.sin(k * 12.9898) * 43758.5453)[0]) * 0.5
        directions = (
            directions + tilt - np.sum(tilt * directions, axis=1, keepdims=True) * directions
        )
        directions, keep = _unit_rows(directions, np.arange(len(directions)))
        fractions.append(float(np.mean(cast(origins[keep], directions))) if len(keep) else 0.0)
    if not closed:
        # An open surface is seen from both sides unless one side is an inside.
        seen_sides = [f for f in fractions if f <= ENCLOSED_FRACTION]
        return float(np.mean(seen_sides)) if seen_sides else 0.0
    return fractions[0]


def is_closed(triangles: ArrayLike) -> bool:
    """Whether every edge of a mesh of triangles (or of any polygons of one size) is shared
    by exactly two of its faces.

    Each edge is hashed (its two point ids, in order) and the hashes of all the edges of
    every face are XORed together: an edge met twice cancels, so the XOR is 0 when no
    edge is open (met once) or non-manifold (three times), as ``vtkFeatureEdges`` counts
    them, at a third of its cost (a million triangles: 0.1 s).  A wrong "closed" needs the
    hashes of the unmatched edges to cancel by chance: about 2**-64.

    Parameters
    ----------
    triangles : (t, k) int
        Point ids, ``k`` per face (3 for triangles, 4 for quads).

    Returns
    -------
    bool
        True for no triangles.

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.shape import is_closed
    >>> tetrahedron = np.array([[0, 1, 2], [0, 3, 1], [1, 3, 2], [2, 3, 0]])
    >>> is_closed(tetrahedron), is_closed(tetrahedron[:3])
    (True, False)
    """
    faces = np.asarray(triangles, dtype=np.uint64)
    corners = faces.shape[-1] if faces.ndim == 2 and faces.size else 3
    t = faces.reshape(-1, corners)
    total = 0
    for first in range(corners):
        second = (first + 1) % corners
        a, b = t[:, first], t[:, second]
        # one 64-bit key per edge (point ids below 2**32), mixed so that keys cannot cancel
        key = np.minimum(a, b)
        key <<= np.uint64(32)
        key |= np.maximum(a, b)
        total ^= int(np.bitwise_xor.reduce(_mix64(key))) if len(key) else 0
    return total == 0


def is_closed_and_oriented(faces: ArrayLike, point_count: int) -> bool:
    """Whether every edge of a mesh is met once in each direction: the mesh is closed and
    its faces are wound consistently, so that the faces a camera outside it sees all wind
    the same way on screen (and back-face culling drops only what is hidden).

    Each directed edge ``(a, b)`` adds ``u[a] v[b] - u[b] v[a]`` (wrapping 64-bit
    products of two fixed random hashes of the point ids): the term is antisymmetric, so
    the sum is 0 when each edge's reverse is met as often as itself, and a lone or
    doubled direction leaves a remainder but by a chance of about 2**-64.  It costs less
    than :func:`is_closed` (a million triangles: 0.05 s against 0.11), which it implies.

    Parameters
    ----------
    faces : (t, k) int
        Point ids, ``k`` per face, each face wound as it is drawn.
    point_count : int
        Points the ids index.

    Returns
    -------
    bool
        True for no faces.

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.shape import is_closed_and_oriented
    >>> tetrahedron = np.array([[0, 1, 2], [0, 3, 1], [1, 3, 2], [2, 3, 0]])
    >>> is_closed_and_oriented(tetrahedron, 4)
    True
    >>> flipped = tetrahedron.copy(); flipped[0] = flipped[0, ::-1]
    >>> is_closed_and_oriented(flipped, 4), is_closed_and_oriented(tetrahedron[:3], 4)
    (False, False)
    """
    faces = np.asarray(faces)
    if faces.size == 0:
        return True
    ids = np.arange(int(point_count), dtype=np.uint64)
    u = _mix64(ids ^ np.uint64(0x9E3779B97F4A7C15))
    v = _mix64(ids + np.uint64(0x632BE59BD9B4E019))
    corner_u, corner_v = u[faces], v[faces]
    corners = faces.shape[1]
    total = np.uint64(0)
    with np.errstate(over="ignore"):
        for first in range(corners):
            second = (first + 1) % corners
            total += np.dot(corner_u[:, first], corner_v[:, second])
            total -= np.dot(corner_u[:, second], corner_v[:, first])
    return bool(total == 0)


def _corner_volumes(triangles: np.ndarray, centre: np.ndarray) -> np.ndarray:
    """(t,) signed volumes (times 6) of the tetrahedra ``centre`` makes with each triangle
    (t, 3, 3); 0 where one is within rounding of flat (it says nothing of its winding)."""
    t = np.asarray(triangles, float) - np.asarray(centre, float)
    if len(t) == 0:
        return np.zeros(0)
    volumes = np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2]))
    scale = float(np.max(np.abs(t))) ** 3
    volumes[~np.isfinite(volumes) | (np.abs(volumes) <= 1e-12 * scale)] = 0.0
    return volumes


def winding_sign(triangles: ArrayLike, centre: ArrayLike) -> int:
    """Which way a sample of a surface's triangles winds about a point inside it.

    ``+1`` when every triangle winds counter-clockwise seen from the side away from
    ``centre`` (outward: OpenGL's front faces are those a camera outside sees), ``-1``
    when every one winds clockwise, ``0`` when they disagree or one is degenerate.  For a
    closed, consistently wound surface (:func:`is_closed_and_oriented`) that is star-shaped
    about ``centre`` (a convex one is, about any point inside it) every triangle agrees.

    Parameters
    ----------
    triangles : (t, 3, 3) float
        Each triangle's corners, in the order it is drawn.
    centre : (3,) float

    Returns
    -------
    int

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.shape import winding_sign
    >>> corners = np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, 1]])[None]
    >>> winding_sign(corners, np.zeros(3)), winding_sign(corners[:, ::-1], np.zeros(3))
    (1, -1)
    """
    return _unanimous(np.sign(_corner_volumes(np.asarray(triangles, float), centre)))


def _unanimous(signs: np.ndarray) -> int:
    """The sign every one of ``signs`` (+1, -1 or 0) has, or 0 if they differ or are none."""
    if len(signs) and np.all(signs == signs[0]):
        return int(signs[0])
    return 0


def signed_volume(points: ArrayLike, faces: ArrayLike) -> float:
    """The volume a closed surface encloses, positive when its faces wind outwards
    (counter-clockwise seen from outside), negative when inwards.

    Parameters
    ----------
    points : (v, 3) float
    faces : (t, k) int
        Each face fanned from its first corner.

    Returns
    -------
    float

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.shape import signed_volume
    >>> tetrahedron = np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]])
    >>> corners = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> inwards = tetrahedron[:, ::-1]
    >>> round(signed_volume(corners, tetrahedron), 6), round(signed_volume(corners, inwards), 6)
    (0.166667, -0.166667)
    """
    points = np.asarray(points, float)
    faces = np.asarray(faces)
    if faces.size == 0:
        return 0.0
    first = points[faces[:, 0]]
    total = 0.0
    for j in range(1, faces.shape[1] - 1):
        total += float(np.sum(first * np.cross(points[faces[:, j]], points[faces[:, j + 1]])))
    return total / 6.0


WINDING_SAMPLE = 256
"""Faces whose winding a :class:`WindingSample` follows."""

WINDING_AGREEMENT = 0.9
"""The fraction of a :class:`WindingSample`'s faces that must wind as they did (or all but
this fraction the other way) for the surface's winding to be known."""


class WindingSample:
    """Which way a closed, consistently wound surface's faces wind, followed cheaply.

    A deformation changes the points, not the faces: the faces wind outwards still unless
    the surface was turned inside out (its points mirrored), which turns the winding of
    every face about the surface's centre.  An even sample of the faces is remembered with
    the sign of its volume about the centre (:func:`winding_sign`'s measure) and which way
    the whole surface winds (:func:`signed_volume`'s sign, or, for a convex surface, the
    sample's own unanimous sign); :meth:`outward` compares the sample now with then.

    Parameters
    ----------
    points : (v, 3) float
    faces : (t, k) int
        Closed and consistently wound (:func:`is_closed_and_oriented`).
    convex : bool
        Whether the surface is known convex (its sample then says which way it winds
        unless it disagrees, and the volume is not summed).

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.shape import WindingSample
    >>> tetrahedron = np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]])
    >>> corners = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> sample = WindingSample(corners, tetrahedron, convex=False)
    >>> centre = np.full(3, 0.5)
    >>> now = corners[sample.ids]
    >>> sample.outward(now, centre), sample.outward(-now, -centre)  # turned inside out
    (1, -1)
    """

    def __init__(self, points: ArrayLike, faces: ArrayLike, *, convex: bool) -> None:
        points = np.asarray(points, float)
        faces = np.asarray(faces)
        self.ids = faces[even_sample(len(faces), WINDING_SAMPLE), :3].astype(np.int64)
        """(s, 3) int: the sampled faces' first three corners."""
        centre = 0.5 * (points.min(axis=0) + points.max(axis=0))
        self.signs = np.sign(_corner_volumes(points[self.ids], centre))
        """(s,) float: each sampled face's winding about the centre then (0: flat)."""
        unanimous = _unanimous(self.signs)  # winding_sign's answer for the sample
        if convex and unanimous:
            self.winding = unanimous
        else:
            self.winding = int(np.sign(signed_volume(points, faces)))
        """+1: the faces wound outwards then; -1: inwards; 0: not known."""

    def outward(self, corners: ArrayLike, centre: ArrayLike) -> int:
        """+1 if the faces wind outwards now, -1 if inwards, 0 if the sample cannot tell.

        ``corners`` (s, 3, 3) float are the sampled faces' corners now (the surface's points
        at :attr:`ids`, in the frame that decides), ``centre`` (3,) the centre of the
        surface's bounds now."""
        corners = np.asarray(corners, float)
        if self.winding == 0 or corners.shape != (*self.ids.shape, 3):
            return 0
        now = np.sign(_corner_volumes(corners, centre))
        counted = (now != 0) & (self.signs != 0)
        if not np.any(counted):
            return 0
        agree = float(np.mean(now[counted] == self.signs[counted]))
        if agree >= WINDING_AGREEMENT:
            return self.winding
        if agree <= 1.0 - WINDING_AGREEMENT:
            return -self.winding
        return 0


def _mix64(x: np.ndarray) -> np.ndarray:
    """SplitMix64's finaliser, in place: uint64 in, well-mixed uint64 out (wrapping)."""
    with np.errstate(over="ignore"):
        x ^= x >> np.uint64(30)
        x *= np.uint64(0xBF58476D1CE4E5B9)
        x ^= x >> np.uint64(27)
        x *= np.uint64(0x94D049BB133111EB)
        x ^= x >> np.uint64(31)
    return x


def _unit_rows(vectors: ArrayLike, index):
    """The rows of ``vectors`` of non-zero finite length, normalised, and their ``index``."""
    length = np.linalg.norm(vectors, axis=1)
    ok = np.isfinite(length) & (length > 1e-12)
    return vectors[ok] / length[ok, None], np.asarray(index)[ok]


def tangent_plane_score(points: ArrayLike, normals: ArrayLike, *, closed: bool) -> float:
    """How far a sampled surface is from convex: a cheap pre-test for :func:`self_visibility`.

    On a convex surface every point lies behind every other point's tangent
    plane.  The score is the largest height of a sample point in front of
    another's tangent plane, over the sample's extent: 0 for a convex
    surface, growing as it folds.  An open surface is scored from both
    sides, since both can be seen.  The cost is that of the sample, not of
    the mesh.

    Parameters
    ----------
    points : (s, 3) float
    normals : (s, 3) float
    closed : bool

    Returns
    -------
    float

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.shape import tangent_plane_score
    >>> t = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    >>> circle = np.column_stack([np.cos(t), np.sin(t), 0 * t])
    >>> round(tangent_plane_score(circle, circle, closed=True), 6)
    0.0
    >>> round(tangent_plane_score(circle, circle, closed=False), 6)  # its inside
    0.707107
    """
    points = np.asarray(points, float)
    normals, index = _unit_rows(np.asarray(normals, float), np.arange(len(points)))
    if len(index) < 2:
        return 0.0
    extent = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0))) or 1.0
    front, behind = _tangent_heights(points[index], normals, points)
    worst = max(front, 0.0 if closed else behind)
    return max(worst, 0.0) / extent


def _tangent_heights(
    origins: np.ndarray, normals: np.ndarray, points: np.ndarray, *, stop_above: float = np.inf
) -> tuple[float, float]:
    """How far ``points`` (n, 3) stand in front of, and behind, the planes through
    ``origins`` (m, 3) with unit ``normals`` (m, 3), at most: ``(front, behind)``.

    64 planes at a time (400 planes against 20,000 points at once would hold 64 MB);
    once ``front`` passes ``stop_above`` the rest are not looked at."""
    offsets = np.sum(normals * origins, axis=1)
    front, behind = -np.inf, -np.inf
    for start in range(0, len(normals), 64):
        heights = normals[start : start + 64] @ points.T - offsets[start : start + 64, None]
        front = max(front, float(np.max(heights)))
        behind = max(behind, float(-np.min(heights)))
        if front > stop_above:
            break
    return front, behind


CONVEX_TOLERANCE = 1e-4
"""Heights in front of a tangent plane below this fraction of the surface's extent count as
behind it (a tessellation's rounding, not a fold)."""


def seen_convex(
    points: ArrayLike,
    normals: ArrayLike,
    *,
    planes: int = 400,
    against: int = 20_000,
    tolerance: float = CONVEX_TOLERANCE,
) -> bool:
    """Whether a closed surface is convex as far as a sample can tell: every one of ``against``
    points lies behind the tangent planes of ``planes`` vertices.

    A mirror ray leaves a convex surface in front of the tangent plane at its start, where
    nothing of the surface lies: such a surface never sees itself, and the ray casts of
    :func:`self_visibility` (and the cell locator they need: 0.12 s for a million triangles)
    can be skipped.  Evenly spaced samples; a fold narrower than their spacing can be missed,
    as :func:`self_visibility`'s 400 rays can miss it.

    Parameters
    ----------
    points : (v, 3) float
    normals : (v, 3) float
        Outward normals.
    planes, against : int
        Vertices whose tangent planes are tested, and points tested against them.
    tolerance : float
        Of the points' extent.

    Returns
    -------
    bool

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.shape import seen_convex
    >>> t = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    >>> circle = np.column_stack([np.cos(t), np.sin(t), 0 * t])
    >>> seen_convex(circle, circle)
    True
    >>> dented = circle * np.where(np.arange(24) == 0, 0.5, 1.0)[:, None]
    >>> seen_convex(dented, circle)
    False
    """
    points = np.asarray(points, float)
    normals = np.asarray(normals, float)
    if len(points) < 2:
        return True
    pick = even_sample(len(points), planes)
    n, pick = _unit_rows(normals[pick], pick)
    if len(pick) == 0:
        return False  # no normals to test with: leave it to the ray casts
    tested = points[even_sample(len(points), against)]
    extent = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0))) or 1.0
    limit = tolerance * extent
    front, _ = _tangent_heights(points[pick], n, tested, stop_above=limit)
    return front <= limit

"""How big each part of a reflection needs to be (pure numpy, no VTK).

Everything pvenvmap sizes to what shows is computed here, with one rounding
rule (:func:`power_of_two_at_least`) and one angular size
(:func:`sphere_half_angle`):

- the cube-face edge, from the reflector's diameter on screen
  (:func:`auto_face_size`);
- the sphere map's edge (:func:`map_size`);
- the disc mesh's subdivisions (:func:`disc_subdivisions`);
- the detail of the proxies that stand in for heavy actors in the faces
  (:func:`face_pixels_across`, :func:`proxy_divisions`);
- the faces' clipping range (:func:`clipping_range`) and the boxes that hold what
  they draw (:func:`captured_boxes`).

Sizes are powers of two so that small camera moves keep the same size, and
with it the same textures, meshes and proxies.

Examples
--------
>>> from pvenvmap.geometry import sizing
>>> sizing.auto_face_size(300.0)  # a reflector 300 px across on screen
256
>>> sizing.map_size(256, screen_diameter=200.0)  # no more texels than show
256
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .spheremap import ERROR_AT_32_DEGREES

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


MIN_FACE = 32
"""Smallest automatic face edge (pixels)."""

MAX_FACE = 512
"""Largest automatic face edge (pixels)."""

MIN_MAP = 64
"""Smallest sphere map drawn for a reflector that is small on screen."""

MAX_PROXY_DIVISIONS = 512
"""Finest clustering grid a proxy is built with."""


def power_of_two_at_least(x: float) -> int:
    """The smallest power of two >= ``x`` (and >= 1), exactly.

    ``2 ** ceil(log2(x))`` is not: ``log2`` rounds 32.000000000000004 to 5.

    Examples
    --------
    >>> from pvenvmap.geometry.sizing import power_of_two_at_least
    >>> [power_of_two_at_least(x) for x in (0.3, 32, 32.000000000000004, 100)]
    [1, 32, 64, 128]
    """
    return 1 << (max(math.ceil(x), 1) - 1).bit_length()


def sphere_half_angle(eye: ArrayLike, center: ArrayLike, radius: float) -> float:
    """Half the angle a sphere subtends seen from ``eye`` (radians).

    Parameters
    ----------
    eye, center : (3,) float
    radius : float

    Returns
    -------
    float
        ``asin(radius / distance)``; ``inf`` when ``eye`` is inside the
        sphere (it fills every direction).

    Examples
    --------
    >>> from pvenvmap.geometry.sizing import sphere_half_angle
    >>> round(sphere_half_angle((0, 0, 2), (0, 0, 0), 1.0), 6)  # 30 degrees
    0.523599
    """
    distance = float(np.linalg.norm(np.asarray(center, float) - np.asarray(eye, float)))
    if distance <= radius:
        return math.inf
    return math.asin(radius / distance)


def screen_diameter(
    eye: ArrayLike,
    center: ArrayLike,
    radius: float,
    *,
    height: int,
    view_angle: float,
    parallel_scale: float | None = None,
) -> float:
    """On-screen diameter (pixels) of a sphere's silhouette.

    Parameters
    ----------
    eye, center : (3,) float
        Camera position and sphere centre (world).
    radius : float
    height : int
        Viewport height in pixels.
    view_angle : float
        The camera's vertical view angle in degrees (perspective).
    parallel_scale : float, optional
        Half the viewport's height in world units, for a parallel
        projection (``view_angle`` is then unused).

    Returns
    -------
    float
        ``inf`` when the camera is inside the sphere.
    """
    if parallel_scale is not None:
        return height * radius / parallel_scale
    half = sphere_half_angle(eye, center, radius)
    if math.isinf(half):
        return math.inf
    return height * math.tan(half) / math.tan(math.radians(view_angle) / 2.0)


def auto_face_size(diameter_pixels: float) -> int:
    """Face size for a reflector ``diameter_pixels`` across on screen.

    A mirror sphere shows its sphere map at 1:1, and the sphere map's centre
    needs half a face texel per screen pixel; half the diameter, as a power
    of two within [:data:`MIN_FACE`, :data:`MAX_FACE`], shows every texel the
    reflection can show.  An infinite diameter (the camera inside the
    reflector's bounding sphere, as close to a large mirror) gets the cap.

    Examples
    --------
    >>> from pvenvmap.geometry.sizing import auto_face_size
    >>> [auto_face_size(d) for d in (10.0, 100.0, 300.0, float("inf"))]
    [32, 64, 256, 512]
    """
    if math.isnan(diameter_pixels) or diameter_pixels <= 0:
        return MIN_FACE
    if math.isinf(diameter_pixels):
        return MAX_FACE
    size = power_of_two_at_least(diameter_pixels / 2.0)
    return int(min(max(size, MIN_FACE), MAX_FACE))


def map_size(face_size: int, *, screen_diameter: float) -> int:
    """Sphere-map edge: twice the face size, but no more texels than show.

    A mirror sphere shows its sphere map at 1:1, so a map larger than the
    reflector's on-screen diameter (as a power of two, at least
    :data:`MIN_MAP`) is wasted fill.

    Examples
    --------
    >>> from pvenvmap.geometry.sizing import map_size
    >>> map_size(128, screen_diameter=1000.0), map_size(128, screen_diameter=90.0)
    (256, 128)
    """
    if not math.isfinite(screen_diameter):
        return 2 * face_size
    return int(min(2 * face_size, power_of_two_at_least(max(screen_diameter, MIN_MAP))))


def auto_subdivisions(face_size: int, map_size: int | None = None) -> int:
    """Disc-mesh detail that keeps its interpolation error under half a texel.

    A face texel at the face centre spans ``2 / face_size`` radians and a
    sphere-map texel at the map's centre ``4 / map_size`` (its radius is
    ``map_size / 2`` texels and ``d theta / d rho = 2`` there); the coarser
    of the two is what shows.  The mesh errs by about
    ``ERROR_AT_32_DEGREES * (32 / n)**2`` degrees; the smallest ``n`` that
    keeps that under half the shown texel is returned: a finer mesh costs
    triangles and shows nothing more.

    Parameters
    ----------
    face_size : int
        Face edge in pixels.
    map_size : int, optional
        Sphere-map edge in pixels (default: twice the face, the finest it
        is ever drawn at).

    Returns
    -------
    int
        At least 8.

    Examples
    --------
    >>> from pvenvmap.geometry.sizing import auto_subdivisions
    >>> [auto_subdivisions(f) for f in (32, 64, 128, 256, 512)]
    [12, 17, 23, 33, 46]
    >>> auto_subdivisions(256, map_size=256)  # a map half as fine as the faces
    23
    """
    if face_size < 1 or (map_size is not None and map_size < 1):
        raise ValueError(f"sizes must be positive, got {face_size!r} and {map_size!r}")
    if map_size is not None:
        face_size = min(face_size, map_size // 2 or 1)
    half_texel = math.degrees(1.0 / face_size)
    return max(8, math.ceil(32.0 * math.sqrt(ERROR_AT_32_DEGREES / half_texel)))


def disc_subdivisions(requested: int | str, face_size: int, map_size: int) -> int:
    """The disc mesh's subdivisions: ``requested``, or :func:`auto_subdivisions`."""
    if requested == "auto":
        return auto_subdivisions(face_size, map_size)
    return int(requested)


def face_pixels_across(centroid: ArrayLike, bounds: ArrayLike | None, face_size: int) -> float:
    """Approximate extent (pixels) of a bounded actor in a 90-degree face.

    Parameters
    ----------
    centroid : (3,) float
        The capture position.
    bounds : (6,) float or None
        The actor's VTK bounds; its bounding sphere is what is measured.  ``None``
        (no bounds: a skybox) gives ``inf``.
    face_size : int

    Returns
    -------
    float
        ``inf`` when the capture point is inside the actor's bounding
        sphere (it may fill every face).
    """
    if bounds is None:
        return math.inf  # no bounds (a skybox): it may fill every face
    b = np.asarray(bounds, dtype=float)
    center = 0.5 * (b[0::2] + b[1::2])
    radius = 0.5 * float(np.linalg.norm(b[1::2] - b[0::2]))
    half = sphere_half_angle(centroid, center, radius)
    if math.isinf(half):
        return math.inf
    return 2.0 * half / (math.pi / 2.0) * face_size


def proxy_divisions(across: float, face_size: int) -> int:
    """Clustering grid for an actor's proxy: one cell per two face pixels.

    The actor's extent ``across`` (pixels, :func:`face_pixels_across`, which
    overstates it) is clamped to the face; the count is rounded up to a
    power of two so that small camera moves reuse the proxy.

    Examples
    --------
    >>> from pvenvmap.geometry.sizing import proxy_divisions
    >>> proxy_divisions(100.0, 256), proxy_divisions(1e9, 2048), proxy_divisions(3.0, 64)
    (64, 512, 8)
    """
    cells = max(min(across, face_size) / 2.0, 8.0)
    return int(min(power_of_two_at_least(cells), MAX_PROXY_DIVISIONS))


def clipping_range(
    centroid: ArrayLike, bounds_list, *, scale: float = 1.0, floor_ratio: float = 1e-5
):
    """Near and far planes that keep every bounded prop in view.

    Parameters
    ----------
    centroid : (3,) float
        Capture position.
    bounds_list : list of (6,) float or None
        VTK bounds of the props to be captured (``None`` for a prop without bounds).
    scale : float, default: 1.0
        ``tan(fov / 2)`` of the faces.  A point at distance ``D`` inside a
        face's frustum has depth at least ``D / sqrt(1 + 2 scale**2)`` (it can
        sit in the frustum's corner), so that is where the near plane goes.
    floor_ratio : float, default: 1e-5
        Smallest near / far ratio, for depth precision.

    Returns
    -------
    tuple of float
        ``(near, far)``; ``(1e-3, 1.0)`` when there is nothing to see.

    Examples
    --------
    >>> from pvenvmap.geometry.sizing import clipping_range
    >>> near, far = clipping_range((0, 0, 0), [(2, 3, -1, 1, -1, 1)])
    >>> round(near, 4), round(far, 4)
    (1.1432, 3.3498)
    """
    c = np.asarray(centroid, dtype=float)
    lo, hi = _valid_boxes(bounds_list)
    farthest = 0.0
    if len(lo):
        corner = _farthest_corners(lo, hi, c)
        farthest = float(np.max(np.linalg.norm(corner - c, axis=1)))
        nearest = float(np.min(np.linalg.norm(np.clip(c, lo, hi) - c, axis=1)))
    if farthest == 0.0:
        return 1e-3, 1.0
    far = farthest * 1.01
    near = max(0.99 * nearest / math.sqrt(1.0 + 2.0 * scale**2), far * floor_ratio)
    return float(near), float(far)


def _valid_boxes(bounds_list, *extras) -> tuple[np.ndarray, ...]:
    """The lower and upper corners, (n, 3) float each, of the props that have bounds, and
    each of ``extras`` (one value per prop) for those props."""
    # None: a prop without bounds (a skybox, drawn at the far plane whatever the range)
    bounded = [x is not None for x in bounds_list]
    b = np.asarray([x for x in bounds_list if x is not None], dtype=float).reshape(-1, 6)
    lo, hi = b[:, 0::2], b[:, 1::2]
    valid = np.all(np.isfinite(b), axis=1) & np.all(lo <= hi, axis=1)
    kept = [np.asarray(extra, dtype=float)[bounded][valid] for extra in extras]
    return (lo[valid], hi[valid], *kept)


def _farthest_corners(lo: np.ndarray, hi: np.ndarray, c: np.ndarray) -> np.ndarray:
    """The corner of each box (lower and upper corners (n, 3) float) farthest from ``c``:
    per axis, the bound farther from it."""
    return np.where(np.abs(lo - c) > np.abs(hi - c), lo, hi)


def texel_angle(face_size: int, scale: float = 1.0) -> float:
    """The angle (radians) a texel spans at the centre of a face ``face_size`` texels across
    whose half-width is ``scale`` (``tan`` of its half field of view): ``2 scale / face_size``,
    the largest of its texels'.

    Examples
    --------
    >>> from pvenvmap.geometry.sizing import texel_angle
    >>> texel_angle(256)
    0.0078125
    """
    return 2.0 * float(scale) / int(face_size)


MAX_CAPTURED_BOXES = 8
"""How many boxes :func:`captured_boxes` gives at most (the search tests a ray against each)."""


def captured_boxes(
    bounds_list,
    centroid: ArrayLike,
    *,
    texel_angle: float,
    widths: ArrayLike | None = None,
    count: int = MAX_CAPTURED_BOXES,
) -> np.ndarray:
    """Boxes that hold every bounded prop a capture draws, a few props' to a box.

    Nothing a capture holds lies outside them (a skybox, drawn at the far plane, is the
    background), so a ray searched through the capture meets nothing before the first of
    them it meets, nor at all where it meets none.  The props' own boxes are kept where
    there are at most ``count``; more are merged two at a time, each time the pair whose
    union adds least surface (what a ray is likelier to meet: the sky above a floor and a
    few objects stays outside every box).

    Parameters
    ----------
    bounds_list : list of (6,) float or None
        VTK bounds of the props (``None`` for a prop without bounds).
    centroid : (3,) float
        The capture point.
    texel_angle : float
        The angle (radians) a texel of the capture spans (:func:`texel_angle`).  Each box
        is padded by two texels at its farthest corner's distance: a nearest-sampled depth
        puts the surface it holds up to half a texel off the true one, so a ray can cross the
        captured surface a little beyond a box's wall.
    widths : (n,) float, optional
        Per prop, the pixels its primitives span across on screen: a point's size, a line's
        width (a point drawn as a 20-pixel sphere covers 10 texels round its centre in every
        face, whatever its data's bounds); 0 (the default) for surfaces.  A box is padded by
        half the widest of its props' besides.
    count : int, default: 8

    Returns
    -------
    (k, 6) float
        ``(xmin, xmax, ymin, ymax, zmin, zmax)`` per box, ``k <= count``; ``k = 0`` when no
        prop has bounds.

    Examples
    --------
    A box whose farthest corner is 2.45 from the centre, texels of 0.01 radians (a pad of
    0.049), and a prop without bounds:

    >>> from pvenvmap.geometry.sizing import captured_boxes
    >>> boxes = captured_boxes([(1, 2, 0, 1, 0, 1), None], (0, 0, 0), texel_angle=0.01)
    >>> boxes.round(3).tolist()
    [[0.951, 2.049, -0.049, 1.049, -0.049, 1.049]]
    """
    if widths is None:
        widths = np.zeros(len(bounds_list))
    lo, hi, width = _valid_boxes(bounds_list, widths)
    if len(lo) > 4 * count:
        # many props: first into 4 * count runs along the axis they spread over most
        centres = 0.5 * (lo + hi)
        axis = int(np.argmax(np.ptp(centres, axis=0)))
        runs = np.array_split(np.argsort(centres[:, axis]), 4 * count)
        lo = np.array([lo[run].min(axis=0) for run in runs])
        hi = np.array([hi[run].max(axis=0) for run in runs])
        width = np.array([width[run].max() for run in runs])
    lo, hi, width = list(lo), list(hi), list(width)
    while len(lo) > count:
        low, high = np.array(lo), np.array(hi)
        union = np.maximum(high[:, None], high[None]) - np.minimum(low[:, None], low[None])
        alone = _surface(high - low)
        added = _surface(union) - alone[:, None] - alone[None]
        np.fill_diagonal(added, np.inf)
        i, j = np.unravel_index(np.argmin(added), added.shape)
        lo[i], hi[i] = np.minimum(lo[i], lo[j]), np.maximum(hi[i], hi[j])
        width[i] = max(width[i], width[j])
        del lo[j], hi[j], width[j]
    if not lo:
        return np.zeros((0, 6))
    low, high = np.array(lo), np.array(hi)
    c = np.asarray(centroid, dtype=float)
    corner = _farthest_corners(low, high, c)
    texels = 2.0 + 0.5 * np.asarray(width)
    pad = texels * texel_angle * np.linalg.norm(corner - c, axis=1)
    # and the float rounding of a depth far from the centre
    pad = pad[:, None] + 1e-6 * np.abs(corner - c).max(axis=1, keepdims=True)
    return np.stack([low - pad, high + pad], axis=-1).reshape(-1, 6)


def _surface(size: np.ndarray) -> np.ndarray:
    """Surface areas of boxes of edges ``size`` (..., 3)."""
    x, y, z = size[..., 0], size[..., 1], size[..., 2]
    return 2.0 * (x * y + y * z + z * x)


def bounding_radius(points: ArrayLike, centre: ArrayLike) -> float:
    """The largest distance of a point from ``centre``.

    Single-precision points are measured in single precision (a deforming million-point
    reflector, on every frame: a float64 copy cost more than the rest), unless the centre
    lies so far from the origin that its rounding would matter (then in double).

    Parameters
    ----------
    points : (n, 3) float
    centre : (3,) float

    Returns
    -------
    float
        0 for no points.

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.sizing import bounding_radius
    >>> bounding_radius(np.array([[1e6, 0, 0], [1e6 + 2, 0, 0]], np.float32), (1e6 + 1, 0, 0))
    1.0
    """
    p = np.asarray(points)
    c = np.asarray(centre, dtype=float)
    if len(p) == 0:
        return 0.0
    if p.dtype == np.float32:
        offsets = p - c.astype(np.float32)
        radius = float(np.sqrt(np.max(np.einsum("ij,ij->i", offsets, offsets))))
        # the centre's rounding to single precision, against a thousandth of the radius
        if 1e-7 * float(np.max(np.abs(c))) <= 1e-3 * radius:
            return radius
    offsets = p.astype(float) - c
    return float(np.sqrt(np.max(np.einsum("ij,ij->i", offsets, offsets))))


def storage_size(
    needed: tuple[int, int], held: tuple[int, int], *, step: int = 64, shrink: bool = True
) -> tuple[int, int]:
    """The size to keep a texture at that must hold ``needed`` texels and holds ``held``.

    Grown in steps of ``step`` (a reflector that moves on screen would otherwise be
    allocated again every frame), and, with ``shrink``, made again at its fit once
    ``needed`` takes less than a quarter of it.

    Examples
    --------
    >>> from pvenvmap.geometry.sizing import storage_size
    >>> storage_size((100, 30), (0, 0)), storage_size((100, 30), (128, 64))
    ((128, 64), (128, 64))
    >>> storage_size((20, 20), (512, 512)), storage_size((20, 20), (512, 512), shrink=False)
    ((64, 64), (512, 512))
    """
    width, height = (max(int(v), 1) for v in needed)
    held = (int(held[0]), int(held[1]))
    fits = width <= held[0] and height <= held[1]
    if fits and (not shrink or 4 * width * height >= held[0] * held[1]):
        return held
    fit = (-(-width // step) * step, -(-height // step) * step)
    return fit if shrink else (max(fit[0], held[0]), max(fit[1], held[1]))

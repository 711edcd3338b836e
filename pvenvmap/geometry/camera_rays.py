"""Camera rays and ray-box geometry (pure numpy, no VTK).

Pixel conventions match a PyVista screenshot: row 0 is the top of the image
and a pixel's ray passes through its centre.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


def camera_rays(composite_matrix, width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """Primary rays through every pixel centre.

    Parameters
    ----------
    composite_matrix : (4, 4) float
        World to normalised-device matrix (VTK's
        ``GetCompositeProjectionTransformMatrix(aspect, -1, 1)``).
    width, height : int
        Image size in pixels.

    Returns
    -------
    origins : (height * width, 3) float
        Points on the near plane, row-major from the top-left pixel.
    directions : (height * width, 3) float
        Unit directions.
    """
    inverse = np.linalg.inv(np.asarray(composite_matrix, dtype=float))
    cols, rows = np.meshgrid(np.arange(width), np.arange(height))
    x = (cols.ravel() + 0.5) / width * 2.0 - 1.0
    y = 1.0 - (rows.ravel() + 0.5) / height * 2.0
    ones = np.ones_like(x)
    near = np.column_stack([x, y, -ones, ones]) @ inverse.T
    far = np.column_stack([x, y, ones, ones]) @ inverse.T
    near = near[:, :3] / near[:, 3:]
    far = far[:, :3] / far[:, 3:]
    directions = far - near
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    return near, directions


def ray_box_exit(
    origins: ArrayLike, directions: ArrayLike, bounds: ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """Where rays starting inside an axis-aligned box leave it.

    Parameters
    ----------
    origins : (n, 3) float
        Inside the box.
    directions : (n, 3) float
    bounds : (6,) float
        ``(xmin, xmax, ymin, ymax, zmin, zmax)``.

    Returns
    -------
    wall : (n,) int
        ``2 * axis + (1 if leaving through the max side else 0)``.
    distance : (n,) float
    """
    o = np.atleast_2d(np.asarray(origins, dtype=float))
    d = np.atleast_2d(np.asarray(directions, dtype=float))
    b = np.asarray(bounds, dtype=float).reshape(3, 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        target = np.where(d > 0, b[:, 1], b[:, 0])
        t = (target - o) / d
    t = np.where(np.isfinite(t) & (t >= 0), t, np.inf)
    axis = np.argmin(t, axis=1)
    rows = np.arange(len(o))
    return 2 * axis + (d[rows, axis] > 0), t[rows, axis]


def ray_box_span(
    origins: ArrayLike, directions: ArrayLike, bounds: ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """The stretch of each ray ``origin + t * direction`` that lies in an axis-aligned box.

    The slab test, as :data:`pvenvmap.methods.localized_glsl.SEARCH_GLSL` runs it to find
    where a ray enters and leaves what the captures drew.

    Parameters
    ----------
    origins : (n, 3) float
        Inside or outside the box.
    directions : (n, 3) float
        Not necessarily unit length (``t`` is in their units); a zero component is a ray
        parallel to that slab.
    bounds : (6,) float
        ``(xmin, xmax, ymin, ymax, zmin, zmax)``.

    Returns
    -------
    enter, leave : (n,) float
        The line is in the box for ``enter <= t <= leave``; the ray (``t >= 0``) meets it
        where ``leave >= max(enter, 0)``.  ``enter > leave`` where the line misses it.

    Examples
    --------
    >>> from pvenvmap.geometry.camera_rays import ray_box_span
    >>> enter, leave = ray_box_span([(0, 0, 0), (0, 0, 5)], [(1, 0, 0), (0, 0, 1)],
    ...                             (-1, 2, -1, 1, -1, 1))
    >>> [float(t) for t in enter], [float(t) for t in leave]
    ([-1.0, -6.0], [2.0, -4.0])
    """
    o = np.atleast_2d(np.asarray(origins, dtype=float))
    d = np.atleast_2d(np.asarray(directions, dtype=float))
    b = np.asarray(bounds, dtype=float).reshape(3, 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        low = (b[:, 0] - o) / d
        high = (b[:, 1] - o) / d
    inside = (o >= b[:, 0]) & (o <= b[:, 1])
    # parallel to a slab: inside it for every t, or never
    parallel = d == 0
    enter = np.where(parallel, np.where(inside, -np.inf, np.inf), np.minimum(low, high))
    leave = np.where(parallel, np.where(inside, np.inf, -np.inf), np.maximum(low, high))
    return np.max(enter, axis=1), np.min(leave, axis=1)


def bounds_about(bounds: ArrayLike, centre: ArrayLike, frame: ArrayLike) -> np.ndarray:
    """An axis-aligned box's bounds about ``centre`` in the axes of ``frame``.

    Parameters
    ----------
    bounds : (6,) float
        ``(xmin, xmax, ymin, ymax, zmin, zmax)`` in world coordinates.
    centre : (3,) float
    frame : (3, 3) float
        A rotation whose columns are the frame's axes in world coordinates (a map's
        frame: the identity for one captured in world orientation).

    Returns
    -------
    (6,) float
        The bounds of the box's corners, ``frame.T @ (corner - centre)``: the box itself
        where the frame is the identity, a box that holds it otherwise.

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.camera_rays import bounds_about
    >>> [float(v) for v in bounds_about((0, 2, 0, 1, 0, 1), (1, 0, 0), np.eye(3))]
    [-1.0, 1.0, 0.0, 1.0, 0.0, 1.0]
    """
    b = np.asarray(bounds, dtype=float).reshape(3, 2)
    corners = np.stack(np.meshgrid(*b, indexing="ij"), axis=-1).reshape(-1, 3)
    local = (corners - np.asarray(centre, dtype=float)) @ np.asarray(frame, dtype=float)
    return np.column_stack([local.min(axis=0), local.max(axis=0)]).ravel()


def ray_sphere(origins: ArrayLike, directions: ArrayLike, center: ArrayLike, radius) -> np.ndarray:
    """Distance to the first hit on a sphere (``inf`` where missed).

    Parameters
    ----------
    origins, directions : (n, 3) float
        Directions unit length.
    center : (3,) float
    radius : float

    Returns
    -------
    (n,) float
    """
    oc = np.asarray(origins, dtype=float) - np.asarray(center, dtype=float)
    d = np.asarray(directions, dtype=float)
    b = np.sum(oc * d, axis=1)
    c = np.sum(oc * oc, axis=1) - radius**2
    disc = b * b - c
    t = -b - np.sqrt(np.maximum(disc, 0.0))
    return np.where((disc >= 0) & (t > 0), t, np.inf)


def screen_rect(
    bounds: ArrayLike, composite_matrix, viewport: tuple[int, int, int, int], *, pad: int = 2
) -> tuple[int, int, int, int]:
    """The pixels a box can cover: its projection's bounding rectangle, padded, in a viewport.

    Parameters
    ----------
    bounds : (6,) float
        ``(xmin, xmax, ymin, ymax, zmin, zmax)``, world.
    composite_matrix : (4, 4) float
        World to normalised-device matrix (VTK's
        ``GetCompositeProjectionTransformMatrix(aspect, -1, 1)``).
    viewport : tuple of int
        ``(x0, y0, width, height)``: the pixels the normalised device square fills (OpenGL's
        convention: y0 is the bottom row).
    pad : int, default: 2
        Pixels added on every side.

    Returns
    -------
    tuple of int
        ``(x0, y0, width, height)`` within ``viewport``: the whole of it when a corner lies
        behind the eye (the projection wraps round), width or height 0 when the box is out
        of view.

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.camera_rays import screen_rect
    >>> screen_rect((-0.5, 0.5, -0.5, 0.5, -0.5, 0.5), np.eye(4), (0, 0, 100, 100), pad=0)
    (25, 25, 50, 50)
    """
    b = np.asarray(bounds, dtype=float)
    corners = np.array([(x, y, z, 1.0) for x in b[0:2] for y in b[2:4] for z in b[4:6]])
    clip = corners @ np.asarray(composite_matrix, dtype=float).T
    x0, y0, width, height = (int(v) for v in viewport)
    w = clip[:, 3]
    if np.any(w <= 1e-9 * np.max(np.abs(w))):
        return (x0, y0, width, height)
    ndc = clip[:, :2] / w[:, None]
    lo = (ndc.min(axis=0) + 1.0) * 0.5 * (width, height)
    hi = (ndc.max(axis=0) + 1.0) * 0.5 * (width, height)
    left = min(max(int(np.floor(lo[0])) - pad, 0), width)
    bottom = min(max(int(np.floor(lo[1])) - pad, 0), height)
    right = max(min(int(np.ceil(hi[0])) + pad, width), left)
    top = max(min(int(np.ceil(hi[1])) + pad, height), bottom)
    return (x0 + left, y0 + bottom, right - left, top - bottom)


def rect_projection(
    rect: tuple[int, int, int, int], viewport: tuple[int, int, int, int]
) -> np.ndarray:
    """The normalised-device transform that fills a target with ``rect`` of a viewport.

    Applied after a camera's projection (``rect_projection(...) @ projection``), it draws
    into a ``width`` x ``height`` target exactly what the camera draws into ``rect`` of
    ``viewport``: target pixel ``(i, j)``'s centre is the viewport's pixel
    ``(x0 + i, y0 + j)``'s, so the fragments there interpolate the same values.

    Parameters
    ----------
    rect : tuple of int
        ``(x0, y0, width, height)``, window pixels, inside ``viewport``.
    viewport : tuple of int
        ``(x0, y0, width, height)``: the window pixels the normalised device square fills.

    Returns
    -------
    (4, 4) float

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.camera_rays import rect_projection
    >>> m = rect_projection((50, 0, 50, 100), (0, 0, 100, 100))
    >>> m @ [0.0, 0.0, 0.5, 1.0]  # the viewport's centre: the target's left edge
    array([-1. ,  0. ,  0.5,  1. ])
    """
    x0, y0, width, height = (float(v) for v in rect)
    vx, vy, vwidth, vheight = (float(v) for v in viewport)
    if width <= 0 or height <= 0:
        raise ValueError(f"rect {rect} covers no pixel")
    sx, sy = vwidth / width, vheight / height
    # the rect's centre in the viewport's normalised device coordinates
    cx = 2.0 * (x0 + 0.5 * width - vx) / vwidth - 1.0
    cy = 2.0 * (y0 + 0.5 * height - vy) / vheight - 1.0
    m = np.eye(4)
    m[0, 0], m[0, 3] = sx, -cx * sx
    m[1, 1], m[1, 3] = sy, -cy * sy
    return m

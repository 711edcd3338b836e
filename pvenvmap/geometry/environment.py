"""What lies infinitely far around a reflector, as colours of directions (pure numpy).

The captures draw everything that is not an object (an environment texture, an image,
the built-in studio, a gradient) as one latitude-longitude texture on a ``vtkSkybox``
in its ``Sphere`` projection, whose shader reads the texture at
``u = atan2(v.z, v.x) / (2 pi) + 1/2``, ``t = atan2(v.y, |(v.x, v.z)|) / pi + 1/2`` for
the direction ``v = R d`` (``R``: the renderer's environment rotation)
(:mod:`pvenvmap.render.backdrop`).  This module makes that texture from a function of
direction, and gives the functions:

- :func:`sample_cube_faces`: a cube map's colour in a direction (VTK's skybox and its
  PBR shader read a PyVista cube map at the direction with ``z`` turned round:
  :func:`pvenvmap.render.backdrop.texture_colour`);
- :func:`sample_lat_long`: an equirectangular image, as a ``vtkSkybox`` in its
  ``Sphere`` projection reads it;
- :func:`studio_colour`: the built-in studio, a soft room lit by a few area lights.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from collections.abc import Callable, Sequence

    from numpy.typing import ArrayLike

# The cube-map table of OpenGL's specification: for the face whose major axis is ``axis``
# (sign ``sign``), the texture's s and t axes are these components of the direction, over
# the major one.
_CUBE_FACES = {
    (0, +1): ((2, -1), (1, -1)),  # +x: s = -z, t = -y
    (0, -1): ((2, +1), (1, -1)),  # -x: s = +z, t = -y
    (1, +1): ((0, +1), (2, +1)),  # +y: s = +x, t = +z
    (1, -1): ((0, +1), (2, -1)),  # -y: s = +x, t = -z
    (2, +1): ((0, +1), (1, -1)),  # +z: s = +x, t = -y
    (2, -1): ((0, -1), (1, -1)),  # -z: s = -x, t = -y
}
_FACE_ORDER = [(0, +1), (0, -1), (1, +1), (1, -1), (2, +1), (2, -1)]


def sample_cube_faces(faces: Sequence[np.ndarray], directions: ArrayLike) -> np.ndarray:
    """Colours of a cube map in each direction (nearest texel).

    Parameters
    ----------
    faces : list of six (h, w, 3) arrays
        The faces in the order +x, -x, +y, -y, +z, -z, each with row 0 first in memory
        (``t = 0``), as VTK uploads them.
    directions : (n, 3) float
        World directions (any length but zero).

    Returns
    -------
    (n, 3) float
        In the faces' own units.

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.environment import sample_cube_faces
    >>> faces = [np.full((2, 2, 3), i, float) for i in range(6)]
    >>> sample_cube_faces(faces, [[1, 0, 0], [0, 0, -1], [0, 2, 0.1]])[:, 0]
    array([0., 5., 2.])
    """
    d = np.asarray(directions, dtype=float).reshape(-1, 3)
    axis = np.argmax(np.abs(d), axis=1)
    major = d[np.arange(len(d)), axis]
    sign = np.where(major >= 0.0, 1, -1)
    out = np.zeros((len(d), faces[0].shape[2]), dtype=float)
    for index, (face_axis, face_sign) in enumerate(_FACE_ORDER):
        on = (axis == face_axis) & (sign == face_sign)
        if not on.any():
            continue
        (s_axis, s_sign), (t_axis, t_sign) = _CUBE_FACES[(face_axis, face_sign)]
        m = np.abs(major[on])
        s = 0.5 * (s_sign * d[on, s_axis] / m + 1.0)
        t = 0.5 * (t_sign * d[on, t_axis] / m + 1.0)
        image = np.asarray(faces[index], dtype=float)
        height, width = image.shape[:2]
        column = np.clip((s * width).astype(int), 0, width - 1)
        row = np.clip((t * height).astype(int), 0, height - 1)
        out[on] = image[row, column]
    return out


def sample_lat_long(image: np.ndarray, directions: ArrayLike, rotation: ArrayLike) -> np.ndarray:
    """Colours of an equirectangular image in each direction, as a sphere skybox reads it.

    Parameters
    ----------
    image : (h, w, 3) array
        Row 0 is ``t = 0`` (straight down in the skybox's frame).
    directions : (n, 3) float
        Unit world directions.
    rotation : (3, 3) float
        The renderer's environment rotation (world to the skybox's frame).

    Returns
    -------
    (n, 3) float

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.environment import sample_lat_long
    >>> image = np.zeros((2, 1, 3)); image[1] = 1.0  # the upper half white
    >>> sample_lat_long(image, [[0, 1, 0], [0, -1, 0]], np.eye(3))[:, 0]
    array([1., 0.])
    """
    v = np.asarray(directions, dtype=float).reshape(-1, 3) @ np.asarray(rotation, float).T
    height, width = image.shape[:2]
    u = 0.5 * np.arctan2(v[:, 2], v[:, 0]) / np.pi + 0.5
    t = np.arctan2(v[:, 1], np.hypot(v[:, 0], v[:, 2])) / np.pi + 0.5
    column = np.clip((u * width).astype(int), 0, width - 1)
    row = np.clip((t * height).astype(int), 0, height - 1)
    return np.asarray(image, dtype=float)[row, column]


# The studio: a grey room (floor darker than the walls, a lighter ceiling) and soft area
# lights over it, as three.js's RoomEnvironment gives a scene with nothing to reflect.
# Each light: (direction from the centre in the studio's frame, x right, y front, z up;
# angular half-size in radians; radiance relative to 1 = white).
STUDIO_LIGHTS = (
    ((0.0, 0.0, 1.0), 0.35, 1.0),
    ((0.8, 0.35, 0.5), 0.22, 0.9),
    ((-0.7, -0.6, 0.4), 0.18, 0.75),
    ((-0.2, 0.95, 0.1), 0.12, 0.6),
)
STUDIO_FLOOR = 0.18
STUDIO_HORIZON = 0.55
STUDIO_CEILING = 0.4


def studio_colour(directions: ArrayLike, up: ArrayLike, front: ArrayLike) -> np.ndarray:
    """The built-in studio's colour in each direction.

    Parameters
    ----------
    directions : (n, 3) float
        Unit world directions.
    up, front : (3,) float
        The studio's up and front (unit, orthogonal; world).

    Returns
    -------
    (n, 3) float
        Grey, 0 to 1: a floor darker than the walls, the walls lightest at the horizon,
        and soft-edged area lights that reach 1.

    Examples
    --------
    >>> from pvenvmap.geometry.environment import studio_colour
    >>> colours = studio_colour([[0, 0, -1], [1, 0, 0], [0, 0, 1]], (0, 0, 1), (0, 1, 0))
    >>> bool(colours[0, 0] < colours[1, 0] < colours[2, 0])  # floor, wall, top light
    True
    """
    d = np.asarray(directions, dtype=float).reshape(-1, 3)
    up, front = np.asarray(up, float), np.asarray(front, float)
    right = np.cross(front, up)
    elevation = d @ up
    # Walls brightest at the horizon, falling to the floor below and the ceiling above.
    wall = np.where(
        elevation < 0.0,
        STUDIO_HORIZON + (STUDIO_FLOOR - STUDIO_HORIZON) * np.sqrt(np.clip(-elevation, 0, 1)),
        STUDIO_HORIZON + (STUDIO_CEILING - STUDIO_HORIZON) * np.clip(elevation, 0, 1),
    )
    grey = wall.copy()
    local = np.stack([d @ right, d @ front, elevation], axis=1)
    for direction, half_size, radiance in STUDIO_LIGHTS:
        axis = np.asarray(direction, float) / np.linalg.norm(direction)
        angle = np.arccos(np.clip(local @ axis, -1.0, 1.0))
        # A soft edge a third of the light's size wide, so no map resolution aliases it.
        weight = np.clip((half_size - angle) / (half_size / 3.0) + 0.5, 0.0, 1.0)
        grey = np.maximum(grey, wall + weight * (radiance - wall))
    return np.repeat(grey[:, None], 3, axis=1)


def lat_long_directions(width: int, height: int, rotation: ArrayLike) -> np.ndarray:
    """World direction at the centre of each texel of the skybox's latitude-longitude texture.

    Parameters
    ----------
    width, height : int
    rotation : (3, 3) float
        The renderer's environment rotation ``R`` (world to the skybox's frame).

    Returns
    -------
    (height, width, 3) float
        Row 0 is ``t`` near 0 (straight down in the skybox's frame).
    """
    u = (np.arange(width) + 0.5) / width
    t = (np.arange(height) + 0.5) / height
    longitude = (u - 0.5) * 2.0 * np.pi
    latitude = (t - 0.5) * np.pi
    lon, lat = np.meshgrid(longitude, latitude)
    v = np.stack([np.cos(lat) * np.cos(lon), np.sin(lat), np.cos(lat) * np.sin(lon)], axis=-1)
    return v @ np.asarray(rotation, dtype=float)  # R^T v: R is orthonormal


def lat_long_image(
    colour: Callable[[np.ndarray], np.ndarray],
    rotation: ArrayLike,
    *,
    width: int = 256,
    height: int = 128,
) -> np.ndarray:
    """A sphere skybox's latitude-longitude texture of ``colour(directions)``.

    Parameters
    ----------
    colour : callable
        ``(n, 3)`` unit world directions to ``(n, 3)`` colours from 0 to 1.
    rotation : (3, 3) float
        The environment rotation of the renderer that draws the skybox.
    width, height : int

    Returns
    -------
    (height, width, 3) uint8
        Row 0 is ``t = 0``, as ``vtkImageData`` stores it.
    """
    directions = lat_long_directions(width, height, rotation).reshape(-1, 3)
    rgb = np.asarray(colour(directions), dtype=float).reshape(height, width, 3)
    return np.clip(np.round(rgb * 255.0), 0, 255).astype(np.uint8)

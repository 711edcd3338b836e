"""A gradient background as a sky around the capture point (pure numpy).

PyVista's gradient background (``set_background(bottom, top=...)``) is drawn in screen
space.  A mirror sees directions, not screen rows: in its reflection the gradient is a
sky dome in the main camera's frame, the top colour straight up (the camera's view-up),
the bottom colour straight down, their mean on the camera's horizon:
``colour(d) = bottom + (top - bottom) * (1 + d . up) / 2``.

The captures draw it as a ``vtkSkybox`` in its ``Sphere`` projection, whose shader
reads a latitude-longitude texture at
``u = atan2(v.z, v.x) / (2 pi) + 1/2``, ``t = atan2(v.y, |(v.x, v.z)|) / pi + 1/2`` for
the direction ``v = R d`` (``R``: the renderer's environment rotation).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


def sky_colour(directions: ArrayLike, bottom: ArrayLike, top: ArrayLike, up: ArrayLike):
    """The dome's colour in each direction.

    Parameters
    ----------
    directions : (n, 3) float
        Unit world directions.
    bottom, top : (3,) float
        The gradient's colours (0 to 1).
    up : (3,) float
        The main camera's view-up (world, unit).

    Returns
    -------
    (n, 3) float

    Examples
    --------
    >>> from pvenvmap.geometry.gradient_sky import sky_colour
    >>> sky_colour([[0, 0, 1], [1, 0, 0], [0, 0, -1]], (0, 0, 0), (1, 1, 1), (0, 0, 1)).round(2)
    array([[1. , 1. , 1. ],
           [0.5, 0.5, 0.5],
           [0. , 0. , 0. ]])
    """
    d = np.asarray(directions, dtype=float).reshape(-1, 3)
    f = 0.5 * (1.0 + np.clip(d @ np.asarray(up, dtype=float), -1.0, 1.0))
    bottom, top = np.asarray(bottom, dtype=float), np.asarray(top, dtype=float)
    return bottom + f[:, None] * (top - bottom)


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


def lat_long_texture(
    bottom: ArrayLike,
    top: ArrayLike,
    up: ArrayLike,
    rotation: ArrayLike,
    *,
    width: int = 128,
    height: int = 64,
) -> np.ndarray:
    """The dome as the skybox's latitude-longitude texture.

    Returns
    -------
    (height, width, 3) uint8
        Row 0 is ``t = 0``, as ``vtkImageData`` stores it.
    """
    directions = lat_long_directions(width, height, rotation).reshape(-1, 3)
    rgb = sky_colour(directions, bottom, top, up).reshape(height, width, 3)
    return np.clip(np.round(rgb * 255.0), 0, 255).astype(np.uint8)

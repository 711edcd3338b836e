"""A gradient background as a sky around the capture point (pure numpy).

PyVista's gradient background (``set_background(bottom, top=...)``) is drawn in screen
space.  A mirror sees directions, not screen rows: in its reflection the gradient is a
sky dome in the main camera's frame, the top colour straight up (the camera's view-up),
the bottom colour straight down, their mean on the camera's horizon:
``colour(d) = bottom + (top - bottom) * (1 + d . up) / 2``.

The captures draw it, as every backdrop, as a latitude-longitude texture on a
``vtkSkybox`` (:func:`pvenvmap.geometry.environment.lat_long_image`).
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

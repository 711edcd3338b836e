"""Fixtures shared by the tests: plotters that always close, and the coloured room."""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

import pvenvmap  # noqa: F401  (makes add_mesh accept dynamic_reflection)
from pvenvmap.tools import regimes, scenes

ROOM_SIZE = regimes.ROOM_WINDOW
ROOM_HALF = regimes.ROOM_HALF


@pytest.fixture
def make_plotter():
    """``make_plotter(**kwargs) -> pyvista.Plotter``, off screen; every one is closed after."""
    made = []

    def make(**kwargs):
        kwargs.setdefault("window_size", (200, 200))
        pl = pv.Plotter(off_screen=True, **kwargs)
        made.append(pl)
        return pl

    yield make
    for pl in made:
        pl.close()
    made.clear()


def render_frame(pl) -> np.ndarray:
    """Render the current state and return the image.

    A PyVista screenshot after the first one returns the last image unless
    the plotter renders first; ``render()`` before the first show is a no-op.
    """
    pl.render()
    return pl.screenshot()


@pytest.fixture
def frame():
    """``frame(plotter) -> (h, w, 3) uint8``: render now and take the screenshot."""
    return render_frame


class Room:
    """A mirror sphere in the six-coloured room (:func:`pvenvmap.tools.scenes.add_room`)."""

    size = ROOM_SIZE
    half = ROOM_HALF
    cameras = scenes.ROOM_CAMERAS

    def __init__(self, make_plotter) -> None:
        self._make = make_plotter

    def __call__(self, **reflection):
        """A plotter with the room and a mirror sphere; returns ``(plotter, reflector)``."""
        pl = self._make(window_size=(ROOM_SIZE, ROOM_SIZE))
        return pl, regimes.add_room_mirror(pl, **reflection)

    def match(self, pl, reflector, image=None, *, palette=scenes.WALL_COLORS, bounds=None):
        """Fraction of the mirror's pixels showing the wall geometry predicts, and the
        prediction."""
        return regimes.room_match(pl, reflector, image, palette=palette, bounds=bounds)


@pytest.fixture
def room(make_plotter):
    """:class:`Room`: ``room(**options)`` builds the scene, ``room.match(pl, reflector)``
    judges it."""
    return Room(make_plotter)

"""The faces a window's reflections may capture in one interactive frame.

While a mouse drag is under way (:mod:`pvenvmap.interaction`) a map whose only change is the
camera's own lights is kept; one whose scene changed (an object dragged with a widget, a
timer moving the scene) must recapture, and sixteen mirrors recapturing their six faces
each would make every interactive frame many plain frames.  The window's reflections share
a budget of faces per interactive frame (``plotter.reflections.interactive_faces``): the
reflectors largest on screen that changed are served first, a map whose update does not fit
is time-sliced (it shows its last complete map until its faces are all captured), and the
first still frame after the interaction captures whatever is left, at full quality.  Frames
a script draws (screenshots, GIFs, movies) run at the still rate and are never limited, nor
is a map only the camera it was made for can look up (``planar``'s mirrored view: an older
one would be drawn out of register), which follows every frame as before.

A face is a sixth of a map's update: at 640x480 one costs about a twentieth of a plain frame
on llvmpipe (`pvenvmap bench`'s ``six_faces``), so the default of
:data:`DEFAULT_INTERACTIVE_FACES` keeps an interactive frame near a plain one whatever the
number of reflectors.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from collections.abc import Sequence

DEFAULT_INTERACTIVE_FACES = 2
"""Faces all of a window's reflections may capture together in one interactive frame: a
changed map of the largest reflector completes in three frames."""


def check_faces(value: int | None) -> int | None:
    """``value`` as a budget of faces (an int from 0, or None for no limit).

    Raises
    ------
    TypeError, ValueError
        Naming what is allowed.

    Examples
    --------
    >>> from pvenvmap.budget import check_faces
    >>> check_faces(3), check_faces(None)
    (3, None)
    """
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(
            f"interactive_faces must be an int (faces per interactive frame) or None, got "
            f"{type(value).__name__}"
        )
    if value < 0:
        raise ValueError(f"interactive_faces must be 0 or more, got {value}")
    return value


class FaceBudget:
    """What is left of one frame's faces.

    Parameters
    ----------
    faces : int or None
        The frame's faces; None: no limit (a still frame).

    Examples
    --------
    >>> from pvenvmap.budget import FaceBudget
    >>> budget = FaceBudget(4)
    >>> budget.take(3), budget.take(3), budget.take(3)
    (3, 1, 0)
    >>> FaceBudget(None).take(6)
    6
    """

    def __init__(self, faces: int | None) -> None:
        self.limited = faces is not None
        self.left = faces

    def take(self, wanted: int) -> int:
        """Up to ``wanted`` faces, as many as are left; they are spent."""
        if self.left is None:
            return wanted
        granted = max(min(int(wanted), self.left), 0)
        self.left -= granted
        return granted


def serving_order(diameters: Sequence[float], frames_waited: Sequence[int]) -> list[int]:
    """Indices of reflectors in the order the budget serves them: by their diameter on
    screen times one more than the frames their changed map has waited, largest first.

    The largest reflectors are served first and most often; a small one waiting behind a
    large one whose scene keeps changing rises a step each frame, so none waits for ever.
    A reflector seen from inside (``inf``) comes before all; ties keep their given order.

    Examples
    --------
    >>> from pvenvmap.budget import serving_order
    >>> serving_order([10.0, 200.0, float("inf"), 50.0], [0, 0, 0, 0])
    [2, 1, 3, 0]
    >>> serving_order([100.0, 40.0], [0, 3])  # the small one has waited three frames
    [1, 0]
    """
    return sorted(range(len(diameters)), key=lambda i: -diameters[i] * (1 + frames_waited[i]))

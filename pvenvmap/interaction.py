"""Whether the frame being drawn is an interactive one (a mouse drag under way).

VTK's convention: while an interaction is under way the interactor style sets the render
window's ``DesiredUpdateRate`` to the interactor's (15 frames a second by default) and, when
it ends, back to its ``StillUpdateRate`` (0.0001), and renders the still frame.  ParaView
draws interactive frames cheaply and a full "still render" after; so does pvenvmap
(docs/performance.md, "Interactive frames"):

- a map whose only change is the camera's own lights (PyVista's default light kit follows
  the camera, so an orbit changes the environment's shading), its turning backdrop, or, for
  the seed's sphere map, the camera's orientation (the lookup turns the old map to the
  camera) is not recaptured while the interaction lasts, and its face size is kept;
- ``localized`` draws the plain cube-map lookup of that map instead of its search;
- a map whose scene did change recaptures within the window's budget of faces per
  interactive frame (:mod:`pvenvmap.budget`), the largest reflectors first.

The first still frame after the interaction recaptures what changed and searches again: it
is the picture a fresh plotter draws at that camera.  Frames a script draws (screenshots,
GIFs, movies) run at the still rate and are always full quality.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from vtkmodules.vtkRenderingCore import vtkRenderWindow

STILL_RATE = 0.0001
"""VTK's default ``StillUpdateRate``, for a window without an interactor."""


def interactive(window: vtkRenderWindow) -> bool:
    """Whether ``window`` is drawing an interactive frame: its ``DesiredUpdateRate`` is
    above its interactor's ``StillUpdateRate`` (VTK's own test of the same, in
    ``vtkRenderWindowInteractor``'s styles).

    Examples
    --------
    >>> import pyvista as pv
    >>> from pvenvmap.interaction import interactive
    >>> pl = pv.Plotter(off_screen=True)
    >>> interactive(pl.render_window)
    False
    >>> pl.render_window.SetDesiredUpdateRate(15.0)  # what a mouse drag sets
    >>> interactive(pl.render_window)
    True
    >>> pl.close()
    """
    interactor = window.GetInteractor()
    still = interactor.GetStillUpdateRate() if interactor is not None else STILL_RATE
    return window.GetDesiredUpdateRate() > max(10.0 * still, 10.0 * STILL_RATE)

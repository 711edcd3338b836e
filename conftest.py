"""Shared test set-up: off-screen rendering, and any VTK warning or error fails the test.

At the repository root so that it also covers the doctests in ``pvenvmap/``.
"""

from __future__ import annotations

import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import pytest
import pyvista as pv
import vtk

pv.OFF_SCREEN = True


class _VtkMessages:
    def __init__(self) -> None:
        self.messages: list[str] = []
        window = vtk.vtkOutputWindow.GetInstance()
        self._window = window
        self._tags = [
            window.AddObserver(event, self._record) for event in ("ErrorEvent", "WarningEvent")
        ]

    def _record(self, _obj, event, message=None) -> None:
        self.messages.append(f"{event}: {message}")

    _record.CallDataType = vtk.VTK_STRING

    def close(self) -> None:
        for tag in self._tags:
            self._window.RemoveObserver(tag)


@pytest.fixture(autouse=True)
def fail_on_vtk_messages():
    """Fail a test that makes VTK print a warning or an error."""
    catcher = _VtkMessages()
    yield catcher
    catcher.close()
    if catcher.messages:
        pytest.fail("VTK reported:\n" + "\n".join(catcher.messages))


@pytest.fixture
def plotter():
    """An off-screen plotter closed after the test."""
    pl = pv.Plotter(off_screen=True, window_size=(200, 200))
    yield pl
    pl.close()

"""Shared test set-up: off-screen rendering, and any VTK warning or error fails the test.

At the repository root so that it also covers the doctests in ``pvenvmap/``.
"""

from __future__ import annotations

import gc
import os
import sys
import weakref

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
# Mesa reports a GL error it raised on stderr ("Mesa: User error: ...") when this is set.
# VTK drains glGetError inside its own frame (vtkOpenGLClearErrorMacro), so an error
# raised in the middle of a frame (a failed blit in a capture) never reaches
# fail_on_gl_errors; Mesa's own report of it does reach fail_on_mesa_errors.
os.environ.setdefault("MESA_DEBUG", "1")

import pytest
import pyvista as pv
import vtk

from pvenvmap.render.framebuffers import gl_errors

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


@pytest.fixture(autouse=True)
def fail_on_gl_errors(monkeypatch):
    """Fail a test after which any frame left an OpenGL error behind."""
    errors: list[str] = []

    def check(window, _event=None):
        for code in gl_errors(window):
            errors.append(f"GL error 0x{code:04x} after a frame of {window.GetClassName()}")

    original = pv.Plotter.__init__

    def init(self, *args, **kwargs):
        original(self, *args, **kwargs)
        self.ren_win.AddObserver("EndEvent", check)

    monkeypatch.setattr(pv.Plotter, "__init__", init)
    yield errors
    if errors:
        pytest.fail("OpenGL reported:\n" + "\n".join(sorted(set(errors))))


@pytest.fixture(autouse=True)
def fail_on_mesa_errors(capfd):
    """Fail a test during which Mesa reported a GL error (MESA_DEBUG, set above)."""
    yield
    captured = capfd.readouterr()
    # Give the output back to pytest's report of the test.
    print(captured.out, end="")
    print(captured.err, end="", file=sys.stderr)
    reports = sorted(
        {line.strip() for line in captured.err.splitlines() if line.startswith("Mesa:")}
    )
    if reports:
        pytest.fail("Mesa reported:\n" + "\n".join(reports))


class _Census:
    """Every plotter and pvenvmap object made, held weakly."""

    def __init__(self) -> None:
        self.alive: weakref.WeakSet = weakref.WeakSet()

    def survivors(self) -> list:
        if len(self.alive):
            gc.collect()  # plotters hold reference cycles
        return list(self.alive)


_CENSUS = _Census()


def _counted(cls) -> None:
    original = cls.__init__

    def init(self, *args, **kwargs):
        original(self, *args, **kwargs)
        _CENSUS.alive.add(self)

    cls.__init__ = init


def _count_objects() -> None:
    # Every DynamicReflection owns a Method, so counting methods counts
    # reflections too; wrapping DynamicReflection.__init__ itself would put a
    # conftest frame under the accuracy warnings it raises.
    from pvenvmap.methods import Method

    for cls in (Method, pv.BasePlotter):
        _counted(cls)


_count_objects()


@pytest.fixture(autouse=True)
def check_gc(request):
    """Fail a test that leaves a plotter or a pvenvmap object alive (PyVista's ``check_gc``).

    A test that means to keep one marks itself ``@pytest.mark.keeps_objects``.
    """
    before = {id(o) for o in _CENSUS.survivors()}
    yield
    if request.node.get_closest_marker("keeps_objects"):
        return
    # A fixture's value stays referenced by the test item until the very end;
    # a closed plotter held that way is not a leak.
    held = {id(v) for v in request.node.funcargs.values()}
    left = [
        o
        for o in _CENSUS.survivors()
        if id(o) not in before and not (id(o) in held and getattr(o, "_closed", False))
    ]
    if left:
        names = sorted({type(o).__name__ for o in left})
        pytest.fail(f"{len(left)} object(s) outlived the test: {', '.join(names)}")


@pytest.fixture
def plotter():
    """An off-screen plotter closed after the test."""
    pl = pv.Plotter(off_screen=True, window_size=(200, 200))
    yield pl
    pl.close()
    del pl

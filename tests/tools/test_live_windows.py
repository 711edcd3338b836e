"""Real windows in a real X server (Xvfb): the demo's interactor, and pyvistaqt's plotters.

The X server is started here; ``.ci/run`` installs it (Debian's ``xvfb``).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

QT_SCRIPT = """
import json, sys
import numpy as np
import pyvista as pv
import pvenvmap
from pyvistaqt import BackgroundPlotter, QtInteractor
from qtpy import QtWidgets

kind = sys.argv[1]
if kind == "background":
    pl = BackgroundPlotter(window_size=(320, 240), show=True)
    app = pl.app
else:
    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([])
    window = QtWidgets.QMainWindow()
    pl = QtInteractor(window)
    window.setCentralWidget(pl.interactor)
    window.resize(320, 240)
    window.show()
pl.set_background("#304050")
pl.add_mesh(pv.Cube(center=(2.0, 0, 0)), color="red", lighting=False)
pl.add_mesh(pv.Cone(center=(-2.0, 0, 0)), color="yellow", lighting=False)
mirror = pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": "spheremap", "resolution": 64})
pl.camera_position = [(0, -5, 1), (0, 0, 0), (0, 0, 1)]
pl.render(); app.processEvents()
reflection = pl.reflections[mirror]
first, before = reflection.captures, pl.screenshot()
pl.camera.azimuth = 60
pl.render(); app.processEvents()
after = pl.screenshot()
changed = float(np.mean(np.abs(before.astype(int) - after.astype(int)).max(-1) > 30))
red = int(((before[..., 0] > 200) & (before[..., 1] < 80)).sum())
print(json.dumps({"captures": [first, reflection.captures], "changed": changed, "red": red}))
pl.close()
"""


@pytest.fixture(scope="module")
def display():
    """A fresh Xvfb display, stopped after the module."""
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        pytest.skip("Xvfb is not installed (apt-get install xvfb; .ci/run installs it)")
    number = 90 + os.getpid() % 9
    server = subprocess.Popen(
        [xvfb, f":{number}", "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    socket = Path(f"/tmp/.X11-unix/X{number}")
    for _ in range(100):
        if socket.exists():
            break
        time.sleep(0.05)
    try:
        yield f":{number}"
    finally:
        server.terminate()
        server.wait(timeout=10)


def run(args, display, tmp_path, **env):
    environment = {k: v for k, v in os.environ.items() if k != "VTK_DEFAULT_OPENGL_WINDOW"}
    environment.update(DISPLAY=display, XDG_RUNTIME_DIR=str(tmp_path), **env)
    result = subprocess.run(
        [sys.executable, *map(str, args)],
        cwd=tmp_path,
        env=environment,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    assert "ERR|" not in result.stderr, result.stderr[-3000:]
    return result.stdout


def test_the_demo_window_follows_its_interactor(display, tmp_path):
    """``pvenvmap demo`` opens a window; dragging with its own mouse events recaptures."""
    out = run(
        ["-m", "pvenvmap", "demo", "--output", tmp_path / "d.png", "--orbit-for", "1"],
        display,
        tmp_path,
    )
    captures = int(out.split("captured ")[1].split()[0])
    assert captures >= 6  # every drag turned the view-dependent map
    assert (tmp_path / "d.png").stat().st_size > 1000


@pytest.mark.parametrize("kind", ["background", "interactor"])
def test_pyvistaqt_plotters_show_a_live_reflection(display, tmp_path, kind):
    pytest.importorskip("pyvistaqt", reason="pyvistaqt comes with the test extra")
    script = tmp_path / "qt.py"
    script.write_text(QT_SCRIPT)
    out = run([script, kind], display, tmp_path, QT_QPA_PLATFORM="xcb")
    result = json.loads(out.strip().splitlines()[-1])
    assert result["red"] > 300  # the red cube, and its reflection, in the window
    assert result["captures"][1] > result["captures"][0]  # turning the camera recaptured
    assert result["changed"] > 0.01


DRAG_SCRIPT = """
import json
import pyvista as pv
import pvenvmap

pl = pv.Plotter(window_size=(320, 240))
pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
pl.add_mesh(pv.Plane(center=(0, 0, -1.5), i_size=8, j_size=8), color="white")
mirror = pl.add_mesh(pv.Sphere(), dynamic_reflection=True)
pl.camera_position = [(5, -5, 3), (0, 0, 0), (0, 0, 1)]
pl.show(interactive_update=True, auto_close=False)
reflection = pl.reflections[mirror]
interactor = pl.iren.interactor
states = []

def state(label):
    states.append([label, reflection.captures, reflection.method.program,
                   pl.render_window.GetDesiredUpdateRate()])

state("shown")
interactor.SetEventPosition(160, 120)
interactor.InvokeEvent("LeftButtonPressEvent")
for step in range(4):
    interactor.SetEventPosition(160 + 10 * (step + 1), 120)
    interactor.InvokeEvent("MouseMoveEvent")
    state("drag")
interactor.InvokeEvent("LeftButtonReleaseEvent")
state("released")
print(json.dumps(states))
pl.close()
"""


def test_a_drag_with_the_interactors_own_events_keeps_the_map_until_it_ends(display, tmp_path):
    """The style sets the window's DesiredUpdateRate while the button is down: those frames
    draw the last map's plain lookup; the release's still frame recaptures and searches."""
    script = tmp_path / "drag.py"
    script.write_text(DRAG_SCRIPT)
    states = json.loads(run([script], display, tmp_path).strip().splitlines()[-1])
    shown, *drags, released = states
    assert shown[2] in ("search", "cached")
    for _label, captures, program, rate in drags:
        assert rate > 1.0, "the style set an interactive rate"
        assert program == "quick"
        assert captures == shown[1], "no recapture while the drag lasts"
    assert released[3] < 1.0
    assert released[2] == "cached"  # searched once per pixel, read back
    assert released[1] == shown[1] + 1, "the still frame recaptures what the camera's lights lit"


BUDGET_SCRIPT = """
import json
import warnings
import pyvista as pv
import pvenvmap

warnings.simplefilter("ignore", pvenvmap.ReflectionAccuracyWarning)
pl = pv.Plotter(window_size=(320, 240))
pl.add_mesh(pv.Plane(center=(0, 0, -1.0), i_size=12, j_size=12), color="white")
ball = pl.add_mesh(pv.Sphere(radius=0.4, center=(0, 0, 1.2)), color="red")
mirrors = [
    pl.add_mesh(pv.Sphere(radius=0.6, center=(x, 0, 0)), dynamic_reflection={"method": "cubemap"})
    for x in (-1.6, 0.0, 1.6)
]
pl.camera_position = [(0.0, -9.0, 4.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
pl.show(interactive_update=True, auto_close=False)
reflections = [pl.reflections[m] for m in mirrors]
interactor = pl.iren.interactor
faces = []
interactor.SetEventPosition(160, 120)
interactor.InvokeEvent("LeftButtonPressEvent")
for step in range(5):
    ball.position = (0.2 * (step + 1), 0.0, 0.0)  # the scene changes during the drag
    before = [r.method.views_rendered for r in reflections]
    interactor.SetEventPosition(160 + 4 * (step + 1), 120)
    interactor.InvokeEvent("MouseMoveEvent")
    faces.append(sum(r.method.views_rendered for r in reflections) - sum(before))
interactor.InvokeEvent("LeftButtonReleaseEvent")
print(json.dumps({"faces": faces, "waiting": [r.waiting_for_budget for r in reflections]}))
pl.close()
"""


def test_a_drag_with_the_interactors_own_events_keeps_to_the_windows_budget(display, tmp_path):
    """An object moved during a real drag: each interactive frame captures no more faces than
    plotter.reflections.interactive_faces, however many mirrors changed."""
    script = tmp_path / "budget.py"
    script.write_text(BUDGET_SCRIPT)
    result = json.loads(run([script], display, tmp_path).strip().splitlines()[-1])
    assert all(count <= 2 for count in result["faces"]), result
    assert sum(result["faces"]) > 0

"""The window's budget of faces for interactive frames (``plotter.reflections.interactive_faces``).

While a drag lasts and the scene itself changes (an object moved by a widget or a timer),
the reflections of a window capture no more faces together than the budget allows, the
largest reflector on screen first, none waiting for ever; the first still frame after the
drag captures the rest, and is the picture a fresh plotter draws.
"""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

import pvenvmap  # noqa: F401
from pvenvmap import budget

# cube maps, whose six faces are the budget's unit, beside near objects they misplace
pytestmark = pytest.mark.filterwarnings("ignore::pvenvmap.ReflectionAccuracyWarning")

SIZE = (320, 240)
CAMERA = [(0.0, -9.0, 4.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
CENTRES = (-2.4, -0.8, 0.8, 2.4)


def _scene(ball_at=(0.0, 0.0, 1.2), centres=CENTRES):
    pl = pv.Plotter(off_screen=True, window_size=SIZE)
    pl.add_mesh(pv.Plane(center=(0, 0, -1.0), i_size=12, j_size=12), color="white")
    ball = pl.add_mesh(pv.Sphere(radius=0.4), color="red")
    ball.position = ball_at
    mirrors = [
        pl.add_mesh(
            pv.Sphere(radius=0.9 if i == 1 else 0.6, center=(x, 0.0, 0.0)),
            dynamic_reflection={"method": "cubemap"},
        )
        for i, x in enumerate(centres)
    ]
    pl.camera_position = CAMERA
    return pl, ball, [pl.reflections[m] for m in mirrors]


def _drag(pl, ball, frames):
    """Interactive frames with the ball moving: the faces each reflection captured."""
    window = pl.render_window
    window.SetDesiredUpdateRate(15.0)
    faces = []
    for i in range(frames):
        ball.position = (0.3 * np.sin(0.7 * (i + 1)), 0.0, 1.2)
        before = [r.method.views_rendered for r in pl.reflections]
        pl.render()
        after = [r.method.views_rendered for r in pl.reflections]
        faces.append([a - b for a, b in zip(after, before, strict=True)])
    window.SetDesiredUpdateRate(0.0001)
    return faces


def test_a_drag_captures_no_more_faces_than_the_budget_largest_first():
    pl, ball, reflections = _scene()
    pl.screenshot()
    assert pl.reflections.interactive_faces == budget.DEFAULT_INTERACTIVE_FACES == 2
    faces = _drag(pl, ball, 16)
    assert all(sum(frame) <= 2 for frame in faces), faces
    assert all(sum(frame) == 2 for frame in faces), "the budget is spent where maps changed"
    # the largest mirror (index 1) is served first; every mirror is served within the drag
    largest = list(pl.reflections).index(reflections[1])
    assert faces[0][largest] == 2
    assert all(sum(frame[i] for frame in faces) > 0 for i in range(len(reflections)))
    waiting = [r for r in reflections if r.waiting_for_budget]
    assert waiting and "interactive budget" in waiting[0].reason
    pl.close()


def test_the_still_frame_after_a_budgeted_drag_is_a_fresh_plotters_picture():
    """One mirror (several would show each other's maps a frame late, as they do without
    a drag: a fresh plotter's first frame shows the others' before they exist)."""
    pl, ball, _ = _scene(centres=(0.8,))
    pl.screenshot()
    assert any(0 < sum(frame) < 6 for frame in _drag(pl, ball, 5)), "the drag was sliced"
    pl.render()  # the interaction has ended: the still frame captures what is left
    image = pl.screenshot().astype(int)
    at = ball.position
    pl.close()
    fresh, _, _ = _scene(ball_at=at, centres=(0.8,))
    expected = fresh.screenshot().astype(int)
    fresh.close()
    np.testing.assert_array_equal(image, expected)


def test_no_budget_and_a_zero_budget():
    pl, ball, _ = _scene()
    pl.screenshot()
    pl.reflections.interactive_faces = 0
    captures = [r.captures for r in pl.reflections]
    assert all(sum(frame) == 0 for frame in _drag(pl, ball, 3))
    assert [r.captures for r in pl.reflections] == captures
    pl.reflections.interactive_faces = None
    assert all(sum(frame) == 6 * len(CENTRES) for frame in _drag(pl, ball, 2))
    pl.close()


def test_frames_a_script_draws_are_never_limited():
    pl, ball, _ = _scene()
    pl.screenshot()
    pl.reflections.interactive_faces = 0
    captures = [r.captures for r in pl.reflections]
    ball.position = (0.5, 0.0, 1.2)
    pl.render()  # the still rate
    assert [r.captures for r in pl.reflections] == [c + 1 for c in captures]
    pl.close()


@pytest.mark.parametrize(
    ("value", "error"), [(-1, ValueError), (1.5, TypeError), (True, TypeError)]
)
def test_a_bad_budget_names_the_option(value, error):
    pl = pv.Plotter(off_screen=True)
    with pytest.raises(error, match="interactive_faces"):
        pl.reflections.interactive_faces = value
    pl.close()


def test_no_reflector_waits_for_ever():
    """One reflector served a frame, the largest's scene changing every frame: every one is
    served, the largest most often."""
    diameters = [400.0, 200.0, 50.0, 10.0]
    waited = [0] * len(diameters)
    served = [0] * len(diameters)
    for _ in range(200):
        first = budget.serving_order(diameters, waited)[0]
        served[first] += 1
        waited = [0 if i == first else w + 1 for i, w in enumerate(waited)]
    assert all(count > 0 for count in served)
    assert served == sorted(served, reverse=True)


def test_a_planar_mirror_follows_every_frame_whatever_the_budget():
    """Its map is the camera's own mirrored view: an older one would be out of register."""
    pl = pv.Plotter(off_screen=True, window_size=SIZE)
    floor = pl.add_mesh(pv.Plane(i_size=8, j_size=8), dynamic_reflection=True)
    ball = pl.add_mesh(pv.Sphere(radius=0.4, center=(0, 0, 1.0)), color="red")
    pl.camera_position = CAMERA
    pl.screenshot()
    reflection = pl.reflections[floor]
    assert reflection.method.name == "planar"
    pl.reflections.interactive_faces = 0
    pl.render_window.SetDesiredUpdateRate(15.0)
    captures = reflection.captures
    for i in range(3):
        ball.position = (0.2 * (i + 1), 0.0, 0.0)
        pl.camera.azimuth += 3.0
        pl.render()
    pl.render_window.SetDesiredUpdateRate(0.0001)
    assert reflection.captures == captures + 3
    pl.close()

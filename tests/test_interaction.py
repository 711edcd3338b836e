"""Interactive frames (a mouse drag under way: VTK's ``DesiredUpdateRate`` convention).

While a drag lasts the map lit by the camera's own lights is kept and ``localized`` draws
its plain cube-map lookup; the first still frame after is the full picture, the one a
fresh plotter draws at that camera.
"""

from __future__ import annotations

import numpy as np
import pyvista as pv

import pvenvmap  # noqa: F401

SIZE = (320, 240)
CAMERA = [(5.0, -5.0, 3.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]


def _scene():
    pl = pv.Plotter(off_screen=True, window_size=SIZE)  # PyVista's light kit: camera lights
    pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
    pl.add_mesh(pv.Plane(center=(0, 0, -1.5), i_size=8, j_size=8), color="white")
    mirror = pl.add_mesh(pv.Sphere(theta_resolution=60, phi_resolution=60), dynamic_reflection=True)
    pl.camera_position = CAMERA
    return pl, pl.reflections[mirror]


def test_an_interactive_orbit_keeps_the_map_and_the_still_frame_after_is_full_quality():
    pl, reflection = _scene()
    pl.screenshot()
    assert reflection.method.name == "localized"
    captures = reflection.captures
    window = pl.render_window
    window.SetDesiredUpdateRate(15.0)  # what the interactor style sets while dragging
    for _ in range(5):
        pl.camera.azimuth += 6.0
        pl.render()
        assert reflection.captures == captures, "the camera's lights alone do not recapture"
        assert reflection.method.program == "quick"
        assert "interaction is under way" in reflection.reason
    window.SetDesiredUpdateRate(0.0001)  # the interaction ends: VTK's still frame
    searches = reflection.method.deferred.searches
    pl.render()
    assert reflection.captures == captures + 1
    # the search, once per pixel, read back by the main view
    assert reflection.method.program == "cached"
    assert reflection.method.deferred.searches == searches + 1
    assert "interaction" not in reflection.reason
    still = pl.screenshot().astype(int)
    camera = pl.camera_position
    pl.close()
    fresh, _ = _scene()
    fresh.camera_position = camera
    expected = fresh.screenshot().astype(int)
    fresh.close()
    np.testing.assert_array_equal(still, expected)


def test_a_script_at_the_still_rate_always_draws_full_quality():
    """Screenshots, GIFs and movies never run at an interactive rate."""
    pl, reflection = _scene()
    pl.screenshot()
    for _ in range(3):
        pl.camera.azimuth += 6.0
        searches = reflection.method.deferred.searches
        pl.render()
        assert reflection.method.program == "cached"
        assert reflection.method.deferred.searches == searches + 1
    pl.close()


def test_the_seeds_sphere_map_is_kept_while_the_camera_turns_and_recaptured_at_rest():
    """A view-dependent sphere map recaptured on every frame of a drag (1.5 plain frames);
    its lookup turns the old map to the camera (pvenvmapEyeToMap) until the still frame."""
    pl = pv.Plotter(off_screen=True, window_size=SIZE)
    pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
    mirror = pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": "spheremap"})
    reflection = pl.reflections[mirror]
    pl.camera_position = CAMERA
    pl.screenshot()
    captures = reflection.captures
    pl.render_window.SetDesiredUpdateRate(15.0)
    for _ in range(4):
        pl.camera.azimuth += 6.0
        pl.render()
    kept = reflection.captures
    pl.render_window.SetDesiredUpdateRate(0.0001)
    pl.render()
    still = pl.screenshot().astype(int)
    camera = pl.camera_position
    at_rest = reflection.captures
    pl.close()
    assert kept == captures and at_rest == captures + 1
    fresh = pv.Plotter(off_screen=True, window_size=SIZE)
    fresh.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
    fresh.add_mesh(pv.Sphere(), dynamic_reflection={"method": "spheremap"})
    fresh.camera_position = camera
    expected = fresh.screenshot().astype(int)
    fresh.close()
    np.testing.assert_array_equal(still, expected)


def test_a_flat_mirror_follows_the_camera_during_a_drag_too():
    """planar's map is the mirrored camera's own view: kept, it would show the old view."""
    pl = pv.Plotter(off_screen=True, window_size=SIZE)
    pl.add_mesh(pv.Cube(center=(0, 0, 1)), color="red")
    floor = pl.add_mesh(pv.Plane(i_size=6, j_size=6), dynamic_reflection={"method": "planar"})
    reflection = pl.reflections[floor]
    pl.camera_position = CAMERA
    pl.screenshot()
    captures = reflection.captures
    pl.render_window.SetDesiredUpdateRate(15.0)
    for _ in range(3):
        pl.camera.azimuth += 6.0
        pl.render()
    dragged = reflection.captures
    pl.close()
    assert dragged == captures + 3

"""Mirrors that see each other: a map that drew another's older map is made again, once."""

from __future__ import annotations

import warnings
from types import SimpleNamespace

import numpy as np
import pytest
import pyvista as pv

from pvenvmap import bounces
from pvenvmap.diagnostics import ReflectionAccuracyWarning
from pvenvmap.geometry import cube
from pvenvmap.tools import measure, scenes


def test_a_newer_map_of_another_is_due_one_bounce_beyond_it_and_no_further():
    other = SimpleNamespace(captures=1, bounce=0)
    seen = bounces.seen_maps([other])
    assert bounces.bounce_due(seen, [other]) is None  # nothing newer
    other.captures = 2
    assert bounces.bounce_due(seen, [other]) == 1
    other.bounce = bounces.MAX_BOUNCES  # itself made for the other's sake: no ping-pong
    assert bounces.bounce_due(seen, [other]) is None


def test_two_mirrors_that_see_each_other_show_each_others_maps_from_the_second_frame():
    """The chart's two spheres: the one captured first drew the other as a disc of the
    background colour (its map not yet made), for good: 15.8 dB against the true mirror
    at 256 px.  The next frame makes it again with the other's map (17.8 dB), and then no
    frame recaptures either."""
    pl = measure.new_plotter(160)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ReflectionAccuracyWarning)
            mirrors = scenes.add_chart_scene(pl, "two", {"method": "localized", "resolution": 128})
        reflections = [pl.reflections[m] for m in mirrors]
        first, _ = measure.error_against_truth(pl.screenshot() / 255.0, pl, mode="surface")
        pl.render()
        second, _ = measure.error_against_truth(pl.screenshot() / 255.0, pl, mode="surface")
        captures = [r.captures for r in reflections]
        for _ in range(3):
            pl.render()
        assert [r.captures for r in reflections] == captures
    finally:
        pl.close()
    assert second["psnr"] >= first["psnr"] + 1.5, (first["psnr"], second["psnr"])
    assert second["wrong_fraction"] < first["wrong_fraction"], (first, second)


def _grid_of_mirrors(options) -> np.ndarray:
    pl = pv.Plotter(off_screen=True, window_size=(240, 180))
    try:
        pl.add_mesh(pv.Plane(center=(0, 0, -0.6), i_size=8, j_size=8), color="white")
        pl.add_mesh(pv.Cube(center=(0.3, -0.2, 1.4)), color="red")
        for i in range(3):
            for j in range(3):
                sphere = pv.Sphere(radius=0.5, center=(1.6 * i - 1.6, 1.6 * j - 1.6, 0.0))
                pl.add_mesh(sphere, color="lightblue", dynamic_reflection=options)
        pl.camera_position = [(6.0, -7.5, 4.5), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
        pl.camera.roll += 20.0  # faces not aligned with the grid
        pl.render()
        return pl.screenshot()
    finally:
        pl.close()


@pytest.mark.parametrize("options", [True, {"method": "cubemap"}])
def test_mirrors_turned_only_in_the_faces_that_can_show_them_draw_as_if_turned_in_all(
    options, monkeypatch
):
    """Each cube face of a capture turns only the other mirrors whose bounding spheres
    reach into the cone holding its frustum to its camera: every mirror a face draws
    must have been turned to it.  Nine mirrors, the default and a cube map, against the
    same scene with every mirror turned in every face (a cone that holds every sphere)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ReflectionAccuracyWarning)
        culled = _grid_of_mirrors(options)
        monkeypatch.setattr(cube, "face_half_angle", lambda scale: np.pi)
        turned_everywhere = _grid_of_mirrors(options)
    assert np.array_equal(culled, turned_everywhere)

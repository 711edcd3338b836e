"""Mirrors that see each other: a map that drew another's older map is made again, once."""

from __future__ import annotations

import warnings
from types import SimpleNamespace

from pvenvmap import bounces
from pvenvmap.diagnostics import ReflectionAccuracyWarning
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

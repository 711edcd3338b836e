"""localized's still frames: the search's colours read back from the screen cache.

A frame where nothing changed draws the reflector with a program that reads its pixel from
the cache the search filled once; any change searches again.  The pictures must be the
search's: identical wherever the cache saw the reflector at a pixel's centre, a neighbour's
colour on the silhouette pixels it did not.
"""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

import pvenvmap  # noqa: F401

SIZE = (400, 300)
CAMERA = [(5.0, -5.0, 3.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]


def _scene(*, mirror_kwargs=None, second=False):
    pl = pv.Plotter(off_screen=True, window_size=SIZE)
    pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
    pl.add_mesh(pv.Plane(center=(0, 0, -1.5), i_size=8, j_size=8), color="white")
    ball = pl.add_mesh(pv.Sphere(center=(0, 2.5, 0), radius=0.5), color="blue")
    mirror = pl.add_mesh(
        pv.Sphere(theta_resolution=60, phi_resolution=60),
        dynamic_reflection={"method": "localized", **(mirror_kwargs or {}).pop("options", {})},
        **{k: v for k, v in (mirror_kwargs or {}).items() if k != "options"},
    )
    if second:
        pl.add_mesh(pv.Sphere(center=(-2.5, 0, 0), radius=0.7), dynamic_reflection=True)
    pl.camera_position = CAMERA
    return pl, pl.reflections[mirror], ball


def _mirror_pixels():
    pl = pv.Plotter(off_screen=True, window_size=SIZE)
    pl.background_color = "black"
    pl.add_mesh(pv.Sphere(theta_resolution=60, phi_resolution=60), color="white", lighting=False)
    pl.camera_position = CAMERA
    mask = pl.screenshot()[..., 0] > 250  # wholly covered pixels
    pl.close()
    return mask


def _agree(a, b, mask):
    return float(np.mean(np.abs(a - b).max(axis=2)[mask] <= 2))


@pytest.mark.parametrize("mirror_kwargs", [{}, {"options": {"reflectivity": 0.6}}])
def test_a_still_frame_reads_the_search_back_and_shows_the_same_picture(mirror_kwargs):
    pl, reflection, _ = _scene(mirror_kwargs=dict(mirror_kwargs))
    first = pl.screenshot().astype(int)  # searched in the main view
    method = reflection.method
    assert method.screen.draws == 0
    for _ in range(3):
        pl.render()
    still = pl.screenshot().astype(int)
    assert method.screen.draws == 1, "the cache is drawn once, on the first still frame"
    mask = _mirror_pixels()
    assert mask.sum() > 3000
    # where a multisampled pixel blends two triangles the cache holds the one at its
    # centre: the same colour where the search is continuous
    assert _agree(still, first, mask) >= 0.99
    changed = np.abs(still - first).max(axis=2) > 2
    assert changed.mean() < 0.01
    pl.close()


@pytest.mark.parametrize(
    "mirror_kwargs", [{"opacity": 0.6}, {"show_edges": True}, {"smooth_shading": False}]
)
def test_what_one_colour_a_pixel_cannot_hold_is_searched_every_frame(mirror_kwargs):
    """A translucent mirror (its hidden layers blend in), flat facets and edges (a pixel on
    a facet's edge blends two facets' colours)."""
    pl, reflection, _ = _scene(mirror_kwargs=dict(mirror_kwargs))
    first = pl.screenshot().astype(int)
    for _ in range(3):
        pl.render()
    still = pl.screenshot().astype(int)
    assert reflection.method.screen.draws == 0
    np.testing.assert_array_equal(still, first)
    pl.close()


def test_any_change_searches_again_and_matches_a_fresh_plotter():
    pl, reflection, ball = _scene()
    pl.screenshot()
    pl.render()
    pl.render()
    assert reflection.method.screen.draws == 1
    ball.position = (0.5, 0.0, 0.0)  # the scene changes: a recapture, and a search
    pl.render()
    moved = pl.screenshot().astype(int)
    fresh, _, fresh_ball = _scene()
    fresh_ball.position = (0.5, 0.0, 0.0)
    expected = fresh.screenshot().astype(int)
    fresh.close()
    np.testing.assert_array_equal(moved, expected)
    pl.camera.azimuth = 10.0  # the camera turns: no recapture, but the search runs again
    pl.render()
    assert reflection.method.screen.draws == 1
    pl.close()


def test_another_reflectors_capture_sees_this_one_searched_not_read_back():
    """Another reflector's faces draw this one with their cameras: the cache's pixels are
    not theirs, so the search program is back before they draw."""
    pl, reflection, ball = _scene(second=True)
    pl.screenshot()
    pl.render()
    pl.render()  # both still, both cached
    assert reflection.method.screen.draws == 1
    ball.position = (0.0, 3.0, 0.0)  # both recapture; each draws the other in its faces
    pl.render()
    pl.render()
    image = pl.screenshot().astype(int)
    fresh, _, fresh_ball = _scene(second=True)
    fresh_ball.position = (0.0, 3.0, 0.0)
    fresh.screenshot()
    expected = fresh.screenshot().astype(int)
    fresh.close()
    pl.close()
    assert np.mean(np.abs(image - expected).max(axis=2) > 2) < 0.01


def test_two_still_reflectors_read_back_and_never_recapture_each_other():
    """A reflector swapping its own programs (search, cached) must not count as a change of
    the scene the other one captures: it would recapture every frame."""
    pl, reflection, _ = _scene(second=True)
    other = next(r for r in pl.reflections if r is not reflection)
    pl.screenshot()
    captures = (reflection.captures, other.captures)
    for _ in range(5):
        pl.render()
    assert (reflection.captures, other.captures) == captures
    assert reflection.method.program == other.method.program == "cached"
    pl.close()

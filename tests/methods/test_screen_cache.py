"""localized's search once per pixel, read back from the screen cache.

A frame where the camera, the map or the reflector changed draws the reflector's rays and
searches each pixel once into the cache (``methods/localized_deferred.py``); the main view
reads its pixel from the cache, and frames where nothing changed search nothing.  The
pictures must be what the search in the surface's own program draws: identical wherever
the cache saw the reflector at a pixel's centre, a neighbour's colour on the silhouette
pixels it did not.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import pyvista as pv

import pvenvmap  # noqa: F401
from pvenvmap.render import screen_cache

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


def _searched_in_the_surface(monkeypatch, **kwargs):
    """The same scene with the search in the reflector's own program, every frame."""
    with monkeypatch.context() as patch:
        patch.setattr(screen_cache, "can_cache", lambda actor: False)
        pl, reflection, _ = _scene(**kwargs)
        image = pl.screenshot().astype(int)
        assert reflection.method.program == "search"
        assert reflection.method.screen.draws == 0
    pl.close()
    return image


@pytest.mark.parametrize("mirror_kwargs", [{}, {"options": {"reflectivity": 0.6}}])
def test_the_search_once_per_pixel_shows_what_the_surface_search_shows(monkeypatch, mirror_kwargs):
    expected = _searched_in_the_surface(monkeypatch, mirror_kwargs=dict(mirror_kwargs))
    pl, reflection, _ = _scene(mirror_kwargs=dict(mirror_kwargs))
    first = pl.screenshot().astype(int)
    method = reflection.method
    assert method.program == "cached"
    assert method.screen.draws == method.deferred.searches == 1
    for _ in range(3):
        pl.render()
    still = pl.screenshot().astype(int)
    assert method.screen.draws == 1, "frames where nothing changed search nothing"
    np.testing.assert_array_equal(still, first)
    mask = _mirror_pixels()
    assert mask.sum() > 3000
    # where a multisampled pixel blends two triangles the cache holds the one at its
    # centre: the same colour where the search is continuous
    assert _agree(first, expected, mask) >= 0.99
    changed = np.abs(first - expected).max(axis=2) > 2
    assert changed.mean() < 0.01
    pl.close()


def test_a_concave_reflector_searched_once_per_pixel_sees_itself(monkeypatch):
    """The self layer (a bowl's inside reflecting itself) in the quad's search as in the
    surface's."""
    bowl = pv.Sphere(theta_resolution=60, phi_resolution=60).clip("z", invert=False)
    with monkeypatch.context() as patch:
        patch.setattr(screen_cache, "can_cache", lambda actor: False)
        expected_pl = pv.Plotter(off_screen=True, window_size=SIZE)
        expected_pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
        mirror = expected_pl.add_mesh(bowl, dynamic_reflection={"method": "localized"})
        expected_pl.camera_position = [(3.0, -3.0, 3.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
        expected = expected_pl.screenshot().astype(int)
        assert expected_pl.reflections[mirror].method.self_layer
        expected_pl.close()
    pl = pv.Plotter(off_screen=True, window_size=SIZE)
    pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
    mirror = pl.add_mesh(bowl, dynamic_reflection={"method": "localized"})
    pl.camera_position = [(3.0, -3.0, 3.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
    image = pl.screenshot().astype(int)
    method = pl.reflections[mirror].method
    assert method.self_layer and method.program == "cached"
    pl.close()
    changed = np.abs(image - expected).max(axis=2) > 2
    assert changed.mean() < 0.01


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
    method = reflection.method
    pl.screenshot()
    pl.render()
    pl.render()
    assert method.deferred.searches == method.screen.draws == 1
    ball.position = (0.5, 0.0, 0.0)  # the scene changes: a recapture, and a search
    pl.render()
    assert method.deferred.searches == 2
    # the camera and the mirror held: the rays drawn for the last search are searched again
    assert method.screen.draws == 1
    moved = pl.screenshot().astype(int)
    fresh, _, fresh_ball = _scene()
    fresh_ball.position = (0.5, 0.0, 0.0)
    expected = fresh.screenshot().astype(int)
    fresh.close()
    np.testing.assert_array_equal(moved, expected)
    captures = reflection.captures
    pl.camera.azimuth = 10.0  # the camera turns: no recapture, but the search runs again
    pl.render()
    assert (method.deferred.searches, method.screen.draws) == (3, 2)
    assert reflection.captures == captures + 1  # the camera's lights turned too
    pl.close()


@pytest.mark.parametrize("second", [False, True])
def test_a_recapture_for_colours_alone_fetches_the_new_colours_without_a_search(second):
    """The cache holds where each pixel's ray met the map, not the colour there: an
    object recoloured, or a light moved, recaptures the map and the main view fetches the
    new colours at the same hits (no rays drawn, no search), a fresh plotter's picture.
    Beside another mirror too, whose own program swaps (its lookup in this one's faces,
    its cached hits in the main view) change nothing either map's depths show."""

    def recoloured(pl, ball):
        ball.prop.color = "yellow"
        pl.renderer.lights[0].intensity = 0.7

    pl, reflection, ball = _scene(second=second)
    mirrors = [r.method for r in pl.reflections]
    pl.screenshot()
    pl.render()
    before = pl.screenshot().astype(int)
    counts = [(m.deferred.searches, m.screen.draws) for m in mirrors]
    captures = reflection.captures
    recoloured(pl, ball)
    pl.render()
    image = pl.screenshot().astype(int)
    assert reflection.captures == captures + 1
    assert [(m.deferred.searches, m.screen.draws) for m in mirrors] == counts
    fresh, _, fresh_ball = _scene(second=second)
    recoloured(fresh, fresh_ball)
    fresh.screenshot()
    expected = fresh.screenshot().astype(int)
    fresh.close()
    pl.close()
    mirror = _mirror_pixels()
    assert (np.abs(image - before).max(axis=2)[mirror] > 8).sum() > 100, "the reflection changed"
    assert np.mean(np.abs(image - expected).max(axis=2) > 2) < 0.001


def test_another_reflectors_capture_sees_this_one_looked_up_not_read_back():
    """Another reflector's faces draw this one with their cameras: the cache's pixels are
    not theirs, so its plain cube-map lookup is in place before they draw."""
    pl, reflection, ball = _scene(second=True)
    pl.screenshot()
    pl.render()  # the one captured first captures again, now that the other has a map
    draws = reflection.method.screen.draws
    pl.render()
    pl.render()  # both still, both cached
    assert reflection.method.screen.draws == draws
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
    first = (reflection.captures, other.captures)
    pl.render()  # the one captured first draws the other's map, which it had not (bounces.py)
    captures = (reflection.captures, other.captures)
    assert sorted(np.subtract(captures, first)) == [0, 1]
    for _ in range(5):
        pl.render()
    assert (reflection.captures, other.captures) == captures
    assert reflection.method.program == other.method.program == "cached"
    pl.close()


def test_a_moved_reflector_is_searched_where_it_is_now(monkeypatch):
    """The cache's renderer draws the reflector where it stands now: moved, the camera
    turned to it, it once drew nothing there (the main view showed the plain cube-map
    lookup, 0.98 of the room's walls where they belong)."""
    from pvenvmap.tools import regimes, scenes

    def moved():
        pl = pv.Plotter(off_screen=True, window_size=(160, 160))
        mirror = regimes.add_room_mirror(pl, method="localized")
        pl.camera_position = scenes.ROOM_CAMERAS[0]
        pl.screenshot()
        mirror.position = (2.0, -1.5, 1.0)
        pl.camera.focal_point = (2.0, -1.5, 1.0)
        pl.render()
        image = pl.screenshot().astype(int)
        draws = pl.reflections[mirror].method.screen.draws
        pl.close()
        return image, draws

    with monkeypatch.context() as patch:
        patch.setattr(screen_cache, "can_cache", lambda actor: False)
        expected, draws = moved()
        assert draws == 0
    image, draws = moved()
    assert draws == 2
    assert np.mean(np.abs(image - expected).max(axis=2) > 2) < 0.01


def test_a_windows_reflectors_share_one_pair_of_ray_textures():
    """Each reflector draws its rays and searches them before the next: one pair of float
    textures, as large as the largest reflector's rectangle on screen, serves them all,
    freed with the last."""
    from pvenvmap.methods.localized_deferred import DeferredSearch

    pl, reflection, _ = _scene(second=True)
    pl.screenshot()
    other = next(r for r in pl.reflections if r is not reflection)
    assert other.method.name == "localized"
    assert reflection.method.deferred.rays is other.method.deferred.rays
    key = pl.render_window.__this__
    size = DeferredSearch._shared[key][0].size
    for r in (reflection, other):
        rect = r.method.screen.rect
        assert rect[2] <= size[0] and rect[3] <= size[1]
        assert r.method.screen.target.size[0] >= rect[2]
    window = pl.render_window.GetActualSize()
    assert size[0] * size[1] < 0.5 * window[0] * window[1]  # not the window's
    pl.reflections.remove(other.actor)
    assert key in DeferredSearch._shared
    pl.render()
    pl.close()
    assert key not in DeferredSearch._shared


def test_a_mirror_in_a_subplot_is_searched_where_its_viewport_is(monkeypatch):
    """The rays and the search's rectangle follow the renderer's viewport, not the window's
    (two mirrors, one per subplot, the right one's rays drawn after the left one's)."""

    def subplots():
        pl = pv.Plotter(off_screen=True, shape=(1, 2), window_size=(480, 240))
        for column, colour in ((0, "red"), (1, "blue")):
            pl.subplot(0, column)
            pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color=colour)
            pl.add_mesh(pv.Plane(center=(0, 0, -1.5), i_size=8, j_size=8), color="white")
            pl.add_mesh(pv.Sphere(theta_resolution=60, phi_resolution=60), dynamic_reflection=True)
            pl.camera_position = CAMERA
        image = pl.screenshot().astype(int)
        programs = [r.method.program for r in pl.reflections]
        pl.close()
        return image, programs

    with monkeypatch.context() as patch:
        patch.setattr(screen_cache, "can_cache", lambda actor: False)
        expected, programs = subplots()
        assert programs == ["search", "search"]
    image, programs = subplots()
    assert programs == ["cached", "cached"]
    changed = np.abs(image - expected).max(axis=2) > 2
    assert changed[:, :240].mean() < 0.01 and changed[:, 240:].mean() < 0.01


def test_a_resized_window_is_searched_at_its_new_size():
    """The rays and the cache follow the window's size: a plotter resized between frames
    draws what a fresh plotter of the new size draws."""
    pl, reflection, _ = _scene()
    pl.screenshot()
    pl.window_size = (300, 360)
    pl.render()
    image = pl.screenshot().astype(int)
    assert image.shape[:2] == (360, 300)
    x0, y0, width, height = reflection.method.screen.rect
    assert x0 >= 0 and x0 + width <= 300 and y0 >= 0 and y0 + height <= 360
    pl.close()
    fresh = pv.Plotter(off_screen=True, window_size=(300, 360))
    fresh.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
    fresh.add_mesh(pv.Plane(center=(0, 0, -1.5), i_size=8, j_size=8), color="white")
    fresh.add_mesh(pv.Sphere(center=(0, 2.5, 0), radius=0.5), color="blue")
    mirror = pv.Sphere(theta_resolution=60, phi_resolution=60)
    fresh.add_mesh(mirror, dynamic_reflection={"method": "localized"})
    fresh.camera_position = CAMERA
    expected = fresh.screenshot().astype(int)
    fresh.close()
    assert np.mean(np.abs(image - expected).max(axis=2) > 2) < 0.005


def test_a_recapture_for_the_lights_alone_searches_nothing_and_keeps_the_far_sides():
    """Turning the camera turns its lights: the colours are captured again, but the depths
    are the scene's: the hits searched in them stand, and the near objects' far sides are
    not drawn again, until the geometry changes.  Each picture is a fresh plotter's."""

    def scene(azimuth, ball_at):
        pl, reflection, ball = _scene()
        pl.add_mesh(pv.Cube(center=(0.0, -6.0, 1.0)), color="yellow")  # far: a background
        ball.position = ball_at
        pl.camera.azimuth = azimuth
        return pl, reflection, ball

    pl, reflection, ball = scene(0.0, (0.0, 0.0, 0.0))
    pl.screenshot()
    method = reflection.method
    assert method.back_layer
    captures, shells = reflection.captures, method.shell_capture.faces_rendered
    searches = method.deferred.searches
    pl.camera.azimuth = 25.0
    pl.render()
    turned = pl.screenshot().astype(int)
    assert reflection.captures == captures + 1, "the camera's lights moved: a recapture"
    assert method.shell_capture.faces_rendered == shells, "no far side drawn again"
    # the camera turned: its rays are new, and searched once
    assert method.deferred.searches == searches + 1
    searches = method.deferred.searches
    pl.render()
    assert method.deferred.searches == searches, "nothing changed: nothing searched"
    ball.position = (0.3, 0.0, 0.2)
    pl.render()
    moved = pl.screenshot().astype(int)
    assert method.shell_capture.faces_rendered > shells, "the geometry changed: far sides too"
    assert method.deferred.searches > searches
    pl.close()
    for image, (azimuth, at) in ((turned, (25.0, (0, 0, 0))), (moved, (25.0, (0.3, 0.0, 0.2)))):
        fresh, _, _ = scene(azimuth, at)
        expected = fresh.screenshot().astype(int)
        fresh.close()
        np.testing.assert_array_equal(image, expected)


def _fresh_and_turned(scene, azimuth=25.0):
    """What a fresh plotter of ``scene()`` draws with its camera turned by ``azimuth``."""
    fresh = scene()[0]
    fresh.camera.azimuth = azimuth
    image = fresh.screenshot().astype(int)
    fresh.close()
    return image


def test_with_every_object_near_the_layer_of_a_solid_background_is_one_texel_of_it():
    """With no object far, the layer behind the near objects holds the background alone; a
    solid one is one colour in every direction: no face of it is drawn, ever, and the
    picture, also after a turn of the camera, is a fresh plotter's."""
    from pvenvmap.methods.localized_glsl import BACK_SKY

    pl, reflection, _ = _scene()
    pl.screenshot()
    method = reflection.method
    assert method.back_layer == BACK_SKY
    assert method.back_map.size == (1, 1) and method.back_capture.faces_rendered == 0
    pl.camera.azimuth = 25.0
    pl.render()
    turned = pl.screenshot().astype(int)
    assert method.back_capture.faces_rendered == 0
    pl.close()
    np.testing.assert_array_equal(turned, _fresh_and_turned(_scene))


def test_with_every_object_near_a_sky_behind_them_is_looked_up_not_searched():
    """A skybox lies at infinity: with no object far, the layer behind the near objects
    holds only it, and a hidden ray looks it up in its direction without searching that
    layer (it was searched as far objects, 8 steps that never met anything).  The layer is
    drawn once: a turn of the camera (its lights) recaptures the colours but draws none of
    its faces again, and the picture is a fresh plotter's."""
    from pvenvmap.methods.localized_glsl import BACK_SKY

    colours = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (0, 255, 255), (255, 0, 255)]
    faces = [pv.Texture(np.tile(np.array(c, np.uint8), (4, 4, 1))).to_image() for c in colours]
    sky = pv.Texture(faces)

    def scene():
        pl, reflection, ball = _scene()
        pl.add_actor(sky.to_skybox())
        return pl, reflection, ball

    pl, reflection, _ = scene()
    pl.screenshot()
    method = reflection.method
    assert method.back_layer == BACK_SKY
    drawn, captures = method.back_capture.faces_rendered, reflection.captures
    assert drawn == 6 and method.back_map.size != (1, 1)
    pl.camera.azimuth = 25.0
    pl.render()
    turned = pl.screenshot().astype(int)
    assert reflection.captures == captures + 1, "the camera's lights moved: a recapture"
    assert method.back_capture.faces_rendered == drawn, "the sky alone: kept"
    pl.close()
    np.testing.assert_array_equal(turned, _fresh_and_turned(scene))


@pytest.mark.parametrize("zoom", [0.4, 3.0])
def test_the_rays_and_the_cache_hold_what_the_mirror_covers_and_no_more(monkeypatch, zoom):
    """The rays and the hits are drawn for the mirror's rectangle on screen alone, the
    camera's projection narrowed to it: small on screen (zoomed out) its textures are a
    fraction of the window's, and cut by the window's edge (zoomed in past its corner)
    it is drawn as far as the window goes; both show what the search in the surface's
    own program shows."""

    def framed(cached: bool):
        with monkeypatch.context() as patch:
            if not cached:
                patch.setattr(screen_cache, "can_cache", lambda actor: False)
            pl, reflection, _ = _scene()
            pl.camera.zoom(zoom)
            pl.camera.azimuth += 25.0  # the mirror off the window's centre
            image = pl.screenshot().astype(int)
            method = reflection.method
            rect, size = method.screen.rect, method.screen.target.size
            rays = method.deferred.rays.size
            pl.close()
        return image, rect, size, rays

    expected, *_ = framed(False)
    image, rect, size, rays = framed(True)
    window = SIZE[0] * SIZE[1]
    x0, y0, width, height = rect
    assert x0 >= 0 and x0 + width <= SIZE[0] and y0 >= 0 and y0 + height <= SIZE[1]
    assert size[0] >= width and size[1] >= height and rays[0] >= width and rays[1] >= height
    if zoom < 1:
        assert size[0] * size[1] < 0.25 * window and rays[0] * rays[1] < 0.25 * window
    else:
        assert width == SIZE[0] or height == SIZE[1] or x0 == 0 or y0 == 0  # cut by an edge
    changed = np.abs(image - expected).max(axis=2) > 2
    assert changed.mean() < 0.01


def test_a_mirror_out_of_view_and_back_draws_what_it_drew_before():
    """Out of view it covers no pixel: nothing is drawn or searched for it, and nothing
    is said; back in view it is drawn for its new rectangle."""
    pl, reflection, _ = _scene()
    first = pl.screenshot().astype(int)
    searches = reflection.method.deferred.searches
    position, focal, up = (np.asarray(v, dtype=float) for v in CAMERA)
    aside = 40.0 * np.cross(focal - position, up) / np.linalg.norm(focal - position)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pl.camera_position = [tuple(position + aside), tuple(focal + aside), tuple(up)]
        pl.render()
        assert 0 in reflection.method.screen.rect[2:]
        assert reflection.method.deferred.searches == searches
        pl.camera_position = CAMERA
        pl.render()
        back = pl.screenshot().astype(int)
    pl.close()
    assert reflection.method.deferred.searches == searches + 1
    assert np.mean(np.abs(back - first).max(axis=2) > 2) < 0.002

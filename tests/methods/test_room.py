"""A mirror inside a room of coloured unlit walls shows, pixel by pixel, the
wall an analytic reflection predicts."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import pyvista as pv

import pvenvmap
from pvenvmap.diagnostics import ReflectionAccuracyWarning
from pvenvmap.geometry import cube, spheremap
from pvenvmap.geometry.camera_rays import ray_box_exit
from pvenvmap.render import actor_data
from pvenvmap.tools import scenes
from pvenvmap.truth import room as room_truth

SIZE = 160
ROOM_HALF = 10.0
ROOM_CAMERAS = scenes.ROOM_CAMERAS
METHODS = list(pvenvmap.methods.ENVIRONMENT_METHODS)
LIVE_METHODS = [m for m in METHODS if m != "pbr_static"]


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("camera", ROOM_CAMERAS, ids=["front", "oblique", "below"])
def test_sphere_shows_predicted_walls(method, camera, room):
    pl, reflector = room(method=method)
    pl.camera_position = camera
    fraction, _ = room.match(pl, reflector)
    pl.close()
    assert fraction > 0.985, f"{method}: only {fraction:.4f} of reflector pixels match"


@pytest.mark.parametrize("method", LIVE_METHODS)
def test_reflection_follows_camera_orbit_and_moving_sphere(method, room):
    pl, reflector = room(method=method)
    pl.camera_position = ROOM_CAMERAS[0]
    first, _ = room.match(pl, reflector)
    captures = pl.reflections[reflector].captures
    pl.camera.azimuth = 70
    pl.camera.elevation = 25
    orbit, _ = room.match(pl, reflector)
    if pl.reflections[reflector].view_dependent:
        assert pl.reflections[reflector].captures > captures
    reflector.position = (2.0, -1.5, 1.0)
    pl.camera.focal_point = (2.0, -1.5, 1.0)
    moved, _ = room.match(pl, reflector)
    pl.close()
    assert min(first, orbit, moved) > 0.985, (first, orbit, moved)


def test_static_baseline_is_captured_once_and_stays_right_under_orbit(room, frame):
    pl, reflector = room(method="pbr_static")
    pl.camera_position = ROOM_CAMERAS[0]
    first, _ = room.match(pl, reflector)
    pl.camera.azimuth = 70
    orbit, _ = room.match(pl, reflector)
    reflector.position = (0.5, 0.0, 0.0)
    frame(pl)
    assert pl.reflections[reflector].captures == 1
    pl.close()
    assert min(first, orbit) > 0.985


def test_added_actor_appears_and_stale_map_is_detected(room):
    """Adding an actor recaptures under "auto"; under "once" the check fails."""
    results = {}
    for policy in ("auto", "once"):
        pl, reflector = room(update=policy)
        pl.camera_position = ROOM_CAMERAS[2]  # the -x wall shows in the mirror
        room.match(pl, reflector)
        # a white panel in front of the -x (red) wall, covering it
        pl.add_mesh(
            pv.Plane(
                center=(-ROOM_HALF + 0.5, 0, 0), direction=(1, 0, 0), i_size=19.5, j_size=19.5
            ),
            color=(1.0, 1.0, 1.0),
            lighting=False,
        )
        # red stays in the palette, so a stale map is seen as red, not white
        palette = [(1.0, 1.0, 1.0), *scenes.WALL_COLORS[1:], scenes.WALL_COLORS[0]]
        bounds = scenes.room_bounds(ROOM_HALF)
        bounds[0] = -ROOM_HALF + 0.5
        results[policy], _ = room.match(pl, reflector, palette=palette, bounds=bounds)
        pl.close()
    assert results["auto"] > 0.985
    assert results["once"] < 0.95


@pytest.mark.parametrize(
    "make_mesh",
    [
        pytest.param(
            lambda: pv.ParametricTorus(ringradius=1.2, crosssectionradius=0.5), id="torus"
        ),
        pytest.param("file", id="loaded-mesh"),
    ],
)
def test_non_sphere_reflectors(make_mesh, tmp_path, room):
    if make_mesh == "file":
        blob = pv.Icosphere(radius=1.0, nsub=4)
        blob.points *= 1.0 + 0.15 * np.sin(3 * blob.points[:, [0]]) * np.cos(
            2 * blob.points[:, [1]]
        )
        path = tmp_path / "blob.ply"
        blob.save(path)
        mesh = pv.read(path)
    else:
        mesh = make_mesh()
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    pl.background_color = (0.0, 0.0, 0.0)
    scenes.add_room(pl, half_size=ROOM_HALF)
    if make_mesh == "file":
        reflector = pl.add_mesh(mesh, dynamic_reflection={"resolution": 128})
    else:  # a torus's inner side sees itself: an environment map says so
        with pytest.warns(ReflectionAccuracyWarning, match="concave"):
            reflector = pl.add_mesh(
                mesh, dynamic_reflection={"resolution": 128, "method": "spheremap"}
            )
    pl.camera_position = [(0.5, -3.5, 3.0), (0, 0, 0), (0, 0, 1)]
    fraction, _ = room.match(pl, reflector)
    pl.close()
    assert fraction > 0.97


def test_auto_gives_a_concave_reflector_the_method_that_sees_itself(make_plotter, recwarn):
    pl = make_plotter()
    scenes.add_room(pl, half_size=ROOM_HALF)
    torus = pl.add_mesh(
        pv.ParametricTorus(ringradius=1.2, crosssectionradius=0.5), dynamic_reflection=True
    )
    pl.screenshot()
    reflection = pl.reflections[torus]
    assert reflection.method.name == "localized" and "concave" in reflection.reason
    assert "self_normals" in reflection.images()  # its own surface, captured as a layer
    assert not [w for w in recwarn if issubclass(w.category, ReflectionAccuracyWarning)]


def test_capture_faces_show_the_walls_their_directions_predict(room, frame):
    """Stage 1 and 2 on their own: every atlas and sphere-map texel."""
    pl, reflector = room(resolution=64, method="spheremap")
    pl.camera_position = ROOM_CAMERAS[1]
    frame(pl)
    reflection = pl.reflections[reflector]
    eye_to_world = cube.eye_to_world_from_view_matrix(actor_data.camera_matrices(pl.renderer)[1])
    frames = cube.face_frames(eye_to_world)
    centroid = reflection.centroid()

    images = reflection.images()
    atlas = images["atlas"][::-1]  # row 0 at the bottom, as GL
    h, w = atlas.shape[:2]
    u, v = np.meshgrid((np.arange(w) + 0.5) / w, (np.arange(h) + 0.5) / h)
    dirs = cube.atlas_to_direction(
        np.column_stack([u.ravel(), v.ravel()]), cube.fov_scale(reflection.face_size), frames
    )
    wall, _ = ray_box_exit(
        np.repeat(centroid[None], len(dirs), 0), dirs, scenes.room_bounds(ROOM_HALF)
    )
    shown = room_truth.classify(atlas, scenes.WALL_COLORS)
    assert np.mean(shown == wall) > 0.97

    smap = images["sphere_map"][::-1]
    n = smap.shape[0]
    s, t = np.meshgrid((np.arange(n) + 0.5) / n, (np.arange(n) + 0.5) / n)
    st = np.column_stack([s.ravel(), t.ravel()])
    inside = np.sum((st - 0.5) ** 2, axis=1) < 0.24
    dirs = spheremap.spheremap_to_direction(st[inside]) @ eye_to_world.T
    wall, _ = ray_box_exit(
        np.repeat(centroid[None], len(dirs), 0), dirs, scenes.room_bounds(ROOM_HALF)
    )
    shown = room_truth.classify(smap.reshape(-1, 3)[inside][None], scenes.WALL_COLORS)
    assert np.mean(shown == wall) > 0.97
    pl.close()


@pytest.mark.parametrize("method", LIVE_METHODS)
def test_a_pure_mirror_leaves_out_its_lighting_without_changing_a_pixel(
    method, monkeypatch, room, frame
):
    """At reflectivity 1 VTK's lighting is not in the shader at all; mixed in
    with weight 0, as for a partial mirror, it would not have shown."""
    from pvenvmap.methods.shaded import ShadedMethod

    pl, reflector = room(method=method)
    pl.camera_position = ROOM_CAMERAS[1]
    unlit = frame(pl)
    assert not pl.reflections[reflector].method.variant.lit
    pl.close()
    choose = ShadedMethod.variant_for.__func__
    monkeypatch.setattr(
        ShadedMethod,
        "variant_for",
        classmethod(lambda cls, *a, **k: dataclasses.replace(choose(cls, *a, **k), lit=True)),
    )
    # a fresh plotter: both are first frames, drawn the same way (a later still frame of
    # localized reads its colours back from the screen cache)
    pl, reflector = room(method=method)
    pl.camera_position = ROOM_CAMERAS[1]
    lit = frame(pl)
    assert pl.reflections[reflector].method.variant.lit
    assert unlit.std() > 20
    np.testing.assert_array_equal(unlit, lit)


def test_partial_reflectivity_mixes_the_lit_surface_and_its_reflection(room, frame):
    images = {}
    for reflectivity in (0.0, 0.5, 1.0):
        pl, reflector = room(reflectivity=reflectivity)
        reflector.prop.color = (0.9, 0.6, 0.2)
        pl.camera_position = ROOM_CAMERAS[1]
        images[reflectivity] = frame(pl).astype(float)
        pl.close()
    from scipy import ndimage

    differ = np.any(np.abs(images[0.0] - images[1.0]) > 40, axis=2)
    assert differ.mean() > 0.05  # the lit surface and the mirror differ over the sphere
    # away from the silhouette, where antialiasing blends in the walls behind
    surface = ndimage.binary_erosion(differ, iterations=2)
    expected = 0.5 * images[0.0] + 0.5 * images[1.0]
    error = np.abs(images[0.5] - expected)[surface]
    # The lit variant is compiled apart, and at the walls' edges the hit colour (filtered over
    # a third of a texel) turns its last-bit differences into a few levels.
    assert np.percentile(error, 99) <= 3 and error.max() <= 10


def test_reflector_never_shows_in_its_own_reflection(room, frame):
    # A white, non-mirror reflector: if the capture saw it, the atlas would
    # be white in every direction (the capture point is inside it).
    pl, reflector = room(reflectivity=0.0)
    reflector.prop.color = (1.0, 1.0, 1.0)
    pl.camera_position = ROOM_CAMERAS[0]
    frame(pl)
    atlas = pl.reflections[reflector].images()["atlas"].reshape(-1, 3)
    near_white = np.all(atlas > 200, axis=1)
    pl.close()
    assert near_white.mean() < 0.001


@pytest.mark.parametrize("method", ["spheremap", "cubemap"])
def test_faces_larger_than_the_window_show_the_predicted_walls(method, room):
    pl, reflector = room(resolution=256, method=method)  # 256-px faces, 160-px window
    pl.camera_position = ROOM_CAMERAS[0]
    fraction, _ = room.match(pl, reflector)
    assert pl.reflections[reflector].face_size == 256
    pl.close()
    assert fraction > 0.985


@pytest.mark.parametrize("update", ["auto", "always"])
def test_tiled_screenshot_shows_the_predicted_walls(update, room, frame):
    """``screenshot(scale=2)`` renders in tiles (VTK's tile viewport): the
    capture, run inside each tile's render, must not be offset by it."""
    pl, reflector = room(update=update)
    pl.camera_position = ROOM_CAMERAS[1]
    frame(pl)
    big = pl.screenshot(scale=2).astype(float)
    assert big.shape[:2] == (2 * SIZE, 2 * SIZE)
    small = big.reshape(SIZE, 2, SIZE, 2, 3).mean(axis=(1, 3))
    fraction, _ = room.match(pl, reflector, image=small)
    pl.close()
    assert fraction > 0.97

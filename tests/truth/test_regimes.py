"""Where each method breaks, measured; and what pvenvmap does about it."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import pyvista as pv

from pvenvmap.diagnostics import ReflectionAccuracyWarning
from pvenvmap.render import actor_data
from pvenvmap.tools import measure, regimes, scenes
from pvenvmap.tools.scenes import ROOM_CAMERAS
from pvenvmap.truth import metrics, reference

ROOM_HALF = 10.0


def test_grazing_rim_is_where_the_sphere_map_degrades():
    sphere = measure.angular_errors(method="spheremap", resolution=128, window=200)
    cube = measure.angular_errors(method="cubemap", resolution=128, window=200)
    s99, c99 = sphere["angular_p99_by_band"], cube["angular_p99_by_band"]
    # the sphere map's last band (150-180 degrees) is its worst, and worse than the cube map's
    assert s99[-1] == max(s99) and s99[-1] > 1.5 * s99[0]
    assert c99[-1] < s99[-1]
    # away from the rim: the sphere map's p95 within 1 degree, the cube map's
    # p99 within a texel of a 128-px face (0.7 degrees)
    assert max(sphere["angular_p95_by_band"][:5]) < 1.0 and max(c99[:5]) < 0.7


def test_near_objects_err_by_parallax_and_are_warned_about():
    close, warned_close = regimes.near_object_error(1.5)
    far, warned_far = regimes.near_object_error(8.0)
    assert close > 2 * far and close > 0.02
    assert warned_close and not warned_far


@pytest.mark.parametrize(
    "mesh",
    [
        pytest.param(pv.Sphere(radius=1.5, start_phi=70, end_phi=180).rotate_x(80), id="bowl"),
        pytest.param(pv.ParametricTorus(ringradius=1.2, crosssectionradius=0.5), id="torus"),
    ],
)
def test_concave_reflectors_are_warned_about(mesh):
    """The shape check runs as the reflector is added, and names that line."""
    pl = measure.new_plotter(120)
    scenes.add_room(pl, half_size=ROOM_HALF)
    with pytest.warns(ReflectionAccuracyWarning, match="concave") as record:
        pl.add_mesh(mesh, dynamic_reflection={"method": "spheremap"})
    assert record[0].filename == __file__
    with warnings.catch_warnings():
        warnings.simplefilter("error", ReflectionAccuracyWarning)
        pl.screenshot()  # said once, not again every frame
    pl.close()


def test_a_reflector_that_becomes_concave_is_warned_about_when_drawn():
    pl = measure.new_plotter(120)
    scenes.add_room(pl, half_size=ROOM_HALF)
    mesh = pv.Sphere(radius=1.0)
    pl.add_mesh(mesh, dynamic_reflection={"method": "spheremap"})
    pl.screenshot()
    mesh.copy_from(pv.ParametricTorus(ringradius=1.2, crosssectionradius=0.5))
    with pytest.warns(ReflectionAccuracyWarning, match="concave") as record:
        pl.render()
    assert record[0].filename == __file__
    pl.close()


def test_concave_bowl_misses_its_self_reflection():
    surface, centroid = regimes.concave_bowl_errors()
    # what it shows is the environment map's truth; the true mirror differs
    assert centroid < 0.05
    assert surface > 3 * centroid


def test_convex_sphere_far_from_everything_warns_nothing(recwarn, room):
    pl, _ = room()
    pl.camera_position = ROOM_CAMERAS[0]
    pl.screenshot()
    pl.close()
    assert not [w for w in recwarn if issubclass(w.category, ReflectionAccuracyWarning)]


def test_camera_inside_the_reflector_warns_and_renders(room):
    pl, _ = room()
    pl.camera_position = [(0.0, 0.0, 0.3), (0, 0, -1), (0, 1, 0)]
    with pytest.warns(ReflectionAccuracyWarning, match="inside the reflector"):
        image = pl.screenshot()
    pl.close()
    assert image.std() > 0  # not a blank frame


@pytest.mark.parametrize("scale", [1e-6, 1e-3, 1e3, 1e7])
def test_extreme_scales(scale):
    assert regimes.scaled_room_fraction(scale) > 0.98


def test_non_uniform_actor_scale():
    assert regimes.non_uniform_fraction() > 0.98


@pytest.mark.parametrize("method", ["spheremap", "cubemap"])
def test_fast_motion_time_slicing_never_shows_a_mixed_map(method, room, frame):
    """With 2 faces a frame, a jump of the reflector shows the old map for two
    frames, then the new one: never a mixture (documented latency)."""
    pl, reflector = room(method=method, faces_per_frame=2)
    pl.camera_position = ROOM_CAMERAS[0]
    for _ in range(3):
        frame(pl)
    before, _ = room.match(pl, reflector)
    reflector.position = (4.0, 3.0, -2.0)
    pl.camera.focal_point = (4.0, 3.0, -2.0)
    reflection = pl.reflections[reflector]
    captures = reflection.captures
    frame(pl)
    frame(pl)
    assert reflection.captures == captures  # still the old, complete map
    after, _ = room.match(pl, reflector)  # third frame completes the update
    assert reflection.captures == captures + 1
    pl.close()
    assert before > 0.985 and after > 0.985


def test_truth_scene_of_a_reflective_plotter_marks_reflectors(room):
    pl, reflector = room()
    scene = reference.scene_from_plotter(pl)
    pl.close()
    assert sum(m.reflector for m in scene.meshes) == 1
    assert metrics.psnr(np.zeros((2, 3)), np.zeros((2, 3))) == float("inf")
    assert actor_data.matrix_to_numpy(reflector.GetMatrix()).shape == (4, 4)


@pytest.mark.parametrize("method", ["spheremap", "cubemap"])
def test_two_reflectors_see_each_other_the_right_way_round(method):
    """Each reflector's lookup is turned to the other's face cameras while they
    capture; without that the pair scored about 15 dB against the centroid truth."""
    point = measure.measure(
        lambda pl, options: scenes.add_chart_scene(pl, "two", options),
        scene="two",
        method=method,
        resolution=128,
        window=200,
        frames=1,
    )
    assert point.psnr_centroid > 21.0

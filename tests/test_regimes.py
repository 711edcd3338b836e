"""Where each method breaks, measured; and what pvenvmap does about it."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import pyvista as pv

from pvenvmap import measure, metrics, reference, scenes, vtkutil
from pvenvmap.diagnostics import ReflectionAccuracyWarning

from .test_render_room import CAMERAS, HALF, frame, match_fraction, room_plotter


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


def near_object_error(distance_ratio, method="spheremap"):
    pl = measure.new_plotter(160)
    pl.background_color = (0.0, 0.0, 0.0)
    scenes.add_room(pl, half_size=HALF)
    cube = pv.Cube(center=(distance_ratio + 0.25, 0, 0), x_length=0.5, y_length=1.5, z_length=1.5)
    pl.add_mesh(cube, color="white", lighting=False)
    pl.add_mesh(
        pv.Sphere(radius=1.0, theta_resolution=90, phi_resolution=90),
        dynamic_reflection={"method": method, "resolution": 128},
    )
    pl.camera_position = [(3.0, -3.0, 0.5), (0, 0, 0), (0, 0, 1)]
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        image = pl.screenshot() / 255.0
    summary, _ = measure.error_against_truth(image, pl, mode="surface")
    pl.close()
    warned = any(issubclass(w.category, ReflectionAccuracyWarning) for w in record)
    return summary["wrong_fraction"], warned


def test_near_objects_err_by_parallax_and_are_warned_about():
    close, warned_close = near_object_error(1.5)
    far, warned_far = near_object_error(8.0)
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
    scenes.add_room(pl, half_size=HALF)
    with pytest.warns(ReflectionAccuracyWarning, match="concave") as record:
        pl.add_mesh(mesh, dynamic_reflection=True)
    assert record[0].filename == __file__
    with warnings.catch_warnings():
        warnings.simplefilter("error", ReflectionAccuracyWarning)
        pl.screenshot()  # said once, not again every frame
    pl.close()


def test_a_reflector_that_becomes_concave_is_warned_about_when_drawn():
    pl = measure.new_plotter(120)
    scenes.add_room(pl, half_size=HALF)
    mesh = pv.Sphere(radius=1.0)
    pl.add_mesh(mesh, dynamic_reflection=True)
    pl.screenshot()
    mesh.copy_from(pv.ParametricTorus(ringradius=1.2, crosssectionradius=0.5))
    with pytest.warns(ReflectionAccuracyWarning, match="concave") as record:
        pl.render()
    assert record[0].filename == __file__
    pl.close()


def concave_bowl_errors(method="spheremap"):
    """Wrong-pixel fractions of a bowl against the true mirror and the centroid truth."""
    pl = measure.new_plotter(160)
    scenes.add_room(pl, half_size=HALF)
    bowl = pv.Sphere(radius=1.5, start_phi=70, end_phi=180, theta_resolution=90, phi_resolution=90)
    pl.camera_position = [(0.6, -4.2, 1.6), (0, 0, 0), (0, 0, 1)]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ReflectionAccuracyWarning)
        pl.add_mesh(bowl.rotate_x(80), dynamic_reflection={"resolution": 128, "method": method})
        image = pl.screenshot() / 255.0
    surface, _ = measure.error_against_truth(image, pl, mode="surface")
    centroid, _ = measure.error_against_truth(image, pl, mode="centroid")
    pl.close()
    return surface["wrong_fraction"], centroid["wrong_fraction"]


def test_concave_bowl_misses_its_self_reflection():
    surface, centroid = concave_bowl_errors()
    # what it shows is the environment map's truth; the true mirror differs
    assert centroid < 0.05
    assert surface > 3 * centroid


def test_convex_sphere_far_from_everything_warns_nothing(recwarn):
    pl, _ = room_plotter()
    pl.camera_position = CAMERAS[0]
    pl.screenshot()
    pl.close()
    assert not [w for w in recwarn if issubclass(w.category, ReflectionAccuracyWarning)]


def test_camera_inside_the_reflector_warns_and_renders():
    pl, _ = room_plotter()
    pl.camera_position = [(0.0, 0.0, 0.3), (0, 0, -1), (0, 1, 0)]
    with pytest.warns(ReflectionAccuracyWarning, match="inside the reflector"):
        image = pl.screenshot()
    pl.close()
    assert image.std() > 0  # not a blank frame


def scaled_room_fraction(scale, method="spheremap"):
    """Matching fraction of the room test with the whole scene scaled."""
    pl = pv.Plotter(off_screen=True, window_size=(160, 160))
    pl.background_color = (0.0, 0.0, 0.0)
    for actor in scenes.add_room(pl, half_size=HALF):
        actor.scale = (scale, scale, scale)
    reflector = pl.add_mesh(
        pv.Sphere(radius=1.0, theta_resolution=90, phi_resolution=90),
        dynamic_reflection={"resolution": 128, "method": method},
    )
    reflector.scale = (scale, scale, scale)
    eye, focus, up = CAMERAS[1]
    pl.camera_position = [tuple(scale * np.array(eye)), focus, up]
    pl.camera.clipping_range = (0.5 * scale, 40 * scale)
    fraction, _ = match_fraction(pl, reflector, bounds=scenes.room_bounds(HALF) * scale)
    pl.close()
    return fraction


@pytest.mark.parametrize("scale", [1e-6, 1e-3, 1e3, 1e7])
def test_extreme_scales(scale):
    assert scaled_room_fraction(scale) > 0.98


def non_uniform_fraction(method="spheremap"):
    """Matching fraction of an ellipsoid made by a non-uniform actor scale."""
    pl, reflector = room_plotter(method=method)
    reflector.scale = (1.6, 1.0, 0.6)
    pl.camera_position = CAMERAS[1]
    fraction, _ = match_fraction(pl, reflector)
    pl.close()
    return fraction


def test_non_uniform_actor_scale():
    assert non_uniform_fraction() > 0.98


@pytest.mark.parametrize("method", ["spheremap", "cubemap"])
def test_fast_motion_time_slicing_never_shows_a_mixed_map(method):
    """With 2 faces a frame, a jump of the reflector shows the old map for two
    frames, then the new one: never a mixture (documented latency)."""
    pl, reflector = room_plotter(method=method, faces_per_frame=2)
    pl.camera_position = CAMERAS[0]
    for _ in range(3):
        frame(pl)
    before, _ = match_fraction(pl, reflector)
    reflector.position = (4.0, 3.0, -2.0)
    pl.camera.focal_point = (4.0, 3.0, -2.0)
    reflection = pl.reflections[reflector]
    captures = reflection.captures
    frame(pl)
    frame(pl)
    assert reflection.captures == captures  # still the old, complete map
    after, _ = match_fraction(pl, reflector)  # third frame completes the update
    assert reflection.captures == captures + 1
    pl.close()
    assert before > 0.985 and after > 0.985


def test_truth_scene_of_a_reflective_plotter_marks_reflectors():
    pl, reflector = room_plotter()
    scene = reference.scene_from_plotter(pl)
    pl.close()
    assert sum(m.reflector for m in scene.meshes) == 1
    assert metrics.psnr(np.zeros((2, 3)), np.zeros((2, 3))) == float("inf")
    assert vtkutil.matrix_to_numpy(reflector.GetMatrix()).shape == (4, 4)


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

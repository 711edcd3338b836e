"""The ray-traced truth agrees with VTK's own render, and the metrics are sound."""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import ndimage

import pvenvmap  # noqa: F401
from pvenvmap.diagnostics import ReflectionAccuracyWarning
from pvenvmap.render import actor_data
from pvenvmap.tools import scenes
from pvenvmap.truth import metrics, reference

SIZE = 160


def edges_of(truth):
    """Pixels next to a change of mesh or of colour: where rasterising and ray
    casting may legitimately pick different sides."""
    idx = truth.mesh_index
    edge = ndimage.maximum_filter(idx, 3) != ndimage.minimum_filter(idx, 3)
    for c in range(3):
        channel = truth.image[..., c]
        edge |= (ndimage.maximum_filter(channel, 3) - ndimage.minimum_filter(channel, 3)) > 0.05
    return edge


def unlit_scene(pl):
    pl.background_color = (0.1, 0.2, 0.3)
    scenes.add_room(pl, half_size=8.0)
    floor = pv.Plane(center=(0, 0, -2), i_size=6, j_size=6, i_resolution=6, j_resolution=6)
    floor.cell_data["checker"] = np.arange(36) % 2
    pl.add_mesh(
        floor, scalars="checker", cmap=["black", "white"], lighting=False, show_scalar_bar=False
    )
    ball = pv.Sphere(center=(2, 1, 0))
    ball.point_data["height"] = ball.points[:, 2]
    pl.add_mesh(ball, scalars="height", lighting=False, show_scalar_bar=False)
    tex_plane = pv.Plane(center=(-2, 2, 0), direction=(1, -1, 0), i_size=2, j_size=2)
    image = np.zeros((8, 8, 3), dtype=np.uint8)
    image[::2, ::2] = (250, 120, 0)
    image[1::2, 1::2] = (0, 200, 90)
    pl.add_mesh(tex_plane, texture=pv.Texture(image), lighting=False)
    sky = pv.Sphere(radius=0.8, center=(0, -2, 1))
    d = (sky.points - sky.center) / 0.8
    sky.point_data["rgb"] = ((0.5 + 0.5 * d) * 255).astype(np.uint8)
    pl.add_mesh(sky, scalars="rgb", rgb=True, lighting=False)


@pytest.mark.parametrize(
    "camera",
    [[(4, -6, 3), (0, 0, 0), (0, 0, 1)], [(-5, 1, 4), (0, 0.5, -1), (0, 0, 1)]],
)
def test_truth_matches_vtk_pixel_for_pixel_except_at_edges(camera):
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    unlit_scene(pl)
    pl.camera_position = camera
    image = pl.screenshot() / 255.0
    composite, view = actor_data.camera_matrices(pl.renderer)
    truth = reference.render_truth(reference.scene_from_plotter(pl), composite, view, SIZE, SIZE)
    pl.close()
    keep = ~edges_of(truth)
    assert keep.mean() > 0.8
    error = np.abs(truth.image - image).max(axis=-1)[keep]
    assert np.mean(error > 2.5 / 255) < 0.002, np.mean(error > 2.5 / 255)


def test_centroid_and_surface_modes_differ_only_by_parallax():
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    scenes.add_room(pl, half_size=10.0)
    pl.add_mesh(pv.Sphere(), dynamic_reflection=True)
    pl.camera_position = [(0, 0, 4), (0, 0, 0), (0, 1, 0)]
    composite, view = actor_data.camera_matrices(pl.renderer)
    scene = reference.scene_from_plotter(pl)
    pl.close()
    surface = reference.render_truth(scene, composite, view, SIZE, SIZE, mode="surface")
    centroid = reference.render_truth(scene, composite, view, SIZE, SIZE, mode="centroid")
    assert surface.reflector.sum() > 1000
    differ = np.any(surface.image != centroid.image, axis=-1)[surface.reflector]
    # a unit sphere in a room of half-size 10: only near wall edges
    assert 0.0 < differ.mean() < 0.1


def test_concave_reflector_sees_itself_only_in_surface_mode():
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    scenes.add_room(pl, half_size=10.0)
    # the inside of a hemisphere bowl faces the camera
    bowl = pv.Sphere(radius=1.5, start_phi=90, end_phi=180).rotate_x(90)
    with pytest.warns(ReflectionAccuracyWarning, match="concave"):
        pl.add_mesh(bowl, dynamic_reflection={"method": "spheremap"})
    pl.camera_position = [(0, -5, 0.5), (0, 0, 0), (0, 0, 1)]
    composite, view = actor_data.camera_matrices(pl.renderer)
    scene = reference.scene_from_plotter(pl)
    pl.close()
    surface = reference.render_truth(scene, composite, view, SIZE, SIZE, mode="surface", bounces=1)
    # with one bounce allowed, a ray that hits the bowl again ends black
    black = np.all(surface.image == 0.0, axis=-1)[surface.reflector]
    assert black.mean() > 0.05
    centroid = reference.render_truth(scene, composite, view, SIZE, SIZE, mode="centroid")
    assert not np.all(centroid.image == 0.0, axis=-1)[centroid.reflector].any()


def test_reference_rejects_bad_input():
    with pytest.raises(ValueError, match="at least one mesh"):
        reference.Scene([])
    scene = reference.Scene(
        [reference.SceneMesh(np.eye(3), np.array([[0, 1, 2]]), np.ones((3, 3)))]
    )
    with pytest.raises(ValueError, match="mode"):
        reference.render_truth(scene, np.eye(4), np.eye(4), 4, 4, mode="bent")


colors = st.lists(st.integers(0, 255), min_size=30, max_size=30).map(
    lambda v: np.reshape(v, (10, 3)) / 255.0
)


@settings(max_examples=50, deadline=None)
@given(colors, colors)
def test_metric_identities(a, b):
    assert metrics.psnr(a, a) == float("inf")
    assert metrics.mean_color_error(a, a) == 0.0
    assert metrics.wrong_fraction(a, a) == 0.0
    assert np.isclose(metrics.mean_color_error(a, b), metrics.mean_color_error(b, a))
    if metrics.mean_color_error(a, b) > 0:
        assert metrics.psnr(a, b) < float("inf")


@settings(max_examples=50, deadline=None)
@given(st.lists(st.floats(-1, 1), min_size=3, max_size=3).filter(lambda v: np.linalg.norm(v) > 0.1))
def test_direction_encoding_round_trips(v):
    d = np.asarray(v)[None] / np.linalg.norm(v)
    decoded = metrics.decode_direction(0.5 + 0.5 * d)
    assert metrics.angular_error_degrees(decoded, d)[0] < 1e-6


def test_bands_split_by_reflection_angle():
    values = np.array([1.0, 2.0, 3.0, 10.0])
    angles = np.array([10.0, 20.0, 100.0, 180.0])
    means = metrics.by_band(values, angles)
    assert means[0] == 1.5 and means[3] == 3.0 and means[5] == 10.0
    assert np.isnan(means[1])

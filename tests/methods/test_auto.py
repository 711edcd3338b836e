"""method="auto" (the default): the method that is right for the reflector and the scene."""

from __future__ import annotations

import pytest
import pyvista as pv

from pvenvmap import ReflectionAccuracyWarning


def test_a_flat_mesh_gets_the_planar_mirror_and_no_near_object_warning(make_plotter, recwarn):
    pl = make_plotter()
    pl.add_mesh(pv.Cube(center=(0, 0, 0.6)), color="red")  # on the floor: near
    floor = pl.add_mesh(pv.Plane(i_size=8, j_size=8), dynamic_reflection=True)
    pl.screenshot()
    reflection = pl.reflections[floor]
    assert reflection.options.method == "auto"
    assert reflection.method.name == "planar" and "flat" in reflection.reason
    assert not [w for w in recwarn if issubclass(w.category, ReflectionAccuracyWarning)]


@pytest.mark.parametrize(
    ("distance", "expected"),
    [(2.0, "localized"), (400.0, "spheremap")],
)
def test_a_curved_mesh_gets_localized_when_objects_are_near(make_plotter, distance, expected):
    pl = make_plotter()
    pl.add_mesh(pv.Cube(center=(distance, 0, 0), x_length=2, y_length=2, z_length=2))
    actor = pl.add_mesh(pv.Sphere(radius=1.0), dynamic_reflection=True)
    pl.screenshot()
    reflection = pl.reflections[actor]
    assert reflection.method.name == expected
    assert ("radii" in reflection.reason) and reflection.reason


def test_auto_decides_again_when_the_reflector_changes(make_plotter, frame):
    pl = make_plotter()
    pl.add_mesh(pv.Cube(center=(0, 0, 1.5)), color="red")
    sheet = pv.Plane(i_size=6, j_size=6, i_resolution=20, j_resolution=20)
    actor = pl.add_mesh(sheet, dynamic_reflection=True)
    frame(pl)
    reflection = pl.reflections[actor]
    assert reflection.method.name == "planar"
    sheet.points[:, 2] = 0.3 * (sheet.points[:, 0] ** 2)  # bent: no longer flat
    sheet.Modified()
    frame(pl)
    assert reflection.method.name == "localized"
    assert reflection.captures >= 1


def test_a_method_asked_for_by_name_is_kept_and_says_so(make_plotter):
    pl = make_plotter()
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": "cubemap"})
    reflection = pl.reflections[actor]
    assert reflection.method.name == "cubemap"
    assert reflection.reason == "method='cubemap' was asked for"


@pytest.mark.parametrize(
    ("bump", "flat"),
    [(0.0, True), (1e-3, False), (0.3, False)],
)
def test_a_large_reflectors_flatness_is_decided_as_on_every_point(bump, flat):
    """A large mesh is fitted on a sample first: far from flat settles it, anything nearer
    is fitted on every point, so one point lifted by a thousandth of the extent (which a
    sample misses) still makes a curved mirror."""
    import numpy as np

    from pvenvmap.methods import auto

    plane = pv.Plane(i_size=1.0, j_size=1.0, i_resolution=120, j_resolution=120)
    assert plane.n_points > auto.FLAT_SAMPLE
    plane.points[plane.n_points // 2 + 1, 2] += bump
    if bump == 0.3:  # far from flat everywhere
        plane.points[:, 2] += 0.3 * np.sin(6.0 * plane.points[:, 0])
    actor = pv.Actor(mapper=pv.DataSetMapper(plane))
    assert auto.reflector_is_flat(actor) is flat
    assert auto.is_flat(plane.points) is flat


def test_world_points_sampled_and_transformed():
    import numpy as np

    from pvenvmap.render.actor_data import world_points

    sphere = pv.Sphere(theta_resolution=100, phi_resolution=100)
    actor = pv.Actor(mapper=pv.DataSetMapper(sphere))
    actor.position = (1.0, 2.0, 3.0)
    sample = world_points(actor, at_most=500)
    assert 250 <= len(sample) <= 500
    offset = np.array([1.0, 2.0, 3.0])
    np.testing.assert_allclose(sample, sphere.points[:: -(-sphere.n_points // 500)] + offset)
    np.testing.assert_allclose(world_points(actor), sphere.points + offset)

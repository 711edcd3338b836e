"""A closed reflector's back faces culled in its own passes: fewer triangles, no pixel changed.

Each scene is drawn twice, in fresh plotters: as the user gets it, and with the culling
turned off; the frames must be the same to the last bit, and the culling must have run
(or, where it would show, must not have).
"""

from __future__ import annotations

import contextlib

import numpy as np
import pytest
import pyvista as pv

from pvenvmap.render import face_culling


def _scene(make_plotter, mesh, *, setup=None, **reflection):
    pl = make_plotter(window_size=(160, 120))
    pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
    pl.add_mesh(pv.Plane(center=(0, 0, -1.2), i_size=6, j_size=6), color="tan")
    actor = pl.add_mesh(mesh, dynamic_reflection=reflection or True, smooth_shading=True)
    pl.add_text("culled?", font_size=10)  # a 2D overlay drawn after: it must not be culled
    pl.camera_position = [(4, -4, 2.5), (0, 0, 0), (0, 0, 1)]
    if setup is not None:
        setup(pl, actor)
    pl.show(auto_close=False)
    pl.camera.azimuth = 10.0  # the second frame: a vtkDataSetMapper's delegate exists now
    pl.render()
    return pl, actor, pl.screenshot()


def _with_and_without(make_plotter, monkeypatch, make_mesh, **kwargs):
    pl, actor, culled = _scene(make_plotter, make_mesh(), **kwargs)
    draws = pl.reflections[actor].culling.culled_draws
    with monkeypatch.context() as patch:
        patch.setattr(face_culling.FaceCulling, "_face_to_cull", lambda self, checks: None)
        _, _, whole = _scene(make_plotter, make_mesh(), **kwargs)
    return culled, whole, draws


def _sphere():
    return pv.Sphere(theta_resolution=60, phi_resolution=40)


@pytest.mark.parametrize("method", ["auto", "spheremap", "cubemap"])
def test_a_closed_sphere_is_culled_and_looks_the_same(make_plotter, monkeypatch, method):
    culled, whole, draws = _with_and_without(make_plotter, monkeypatch, _sphere, method=method)
    assert draws > 0
    np.testing.assert_array_equal(culled, whole)


def _turned_inside_out():
    sphere = _sphere()
    sphere.points = -sphere.points  # a point reflection: every face now winds inwards
    sphere.point_data["Normals"] = -sphere.point_data["Normals"]  # and they point out
    return sphere


def _wound_inwards():
    sphere = _sphere()
    sphere.faces = sphere.faces.reshape(-1, 4)[:, [0, 3, 2, 1]].ravel()
    return sphere


@pytest.mark.parametrize("make_mesh", [_turned_inside_out, _wound_inwards])
def test_a_surface_wound_inwards_has_its_front_faces_culled(make_plotter, monkeypatch, make_mesh):
    culled, whole, draws = _with_and_without(make_plotter, monkeypatch, make_mesh)
    assert draws > 0
    np.testing.assert_array_equal(culled, whole)


def _mirrored_camera(pl, _actor):
    from vtkmodules.vtkCommonMath import vtkMatrix4x4

    flip = vtkMatrix4x4()
    flip.SetElement(0, 0, -1.0)
    pl.camera.SetModelTransformMatrix(flip)


def _mirrored_actor(_pl, actor):
    actor.scale = (-1.0, 1.0, 1.0)


def _parallel(pl, _actor):
    pl.enable_parallel_projection()


@pytest.mark.parametrize("setup", [_mirrored_camera, _mirrored_actor, _parallel])
def test_a_mirroring_transform_turns_which_faces_are_culled(make_plotter, monkeypatch, setup):
    """(And a parallel projection, which mirrors nothing, culls as a perspective one does.)"""
    culled, whole, draws = _with_and_without(make_plotter, monkeypatch, _sphere, setup=setup)
    assert draws > 0
    np.testing.assert_array_equal(culled, whole)


def _camera_inside(pl, _actor):
    pl.camera_position = [(0.1, -0.1, 0.05), (1, 0, 0), (0, 0, 1)]


def _translucent(_pl, actor):
    actor.prop.opacity = 0.6


def _clipped(_pl, actor):
    import vtk

    plane = vtk.vtkPlane()
    plane.SetNormal(0, 0, -1)
    actor.mapper.AddClippingPlane(plane)  # the top half cut off: open


def _users_front_culling(_pl, actor):
    actor.prop.culling = "front"


def _shadows(pl, _actor):
    pl.enable_shadows()


@pytest.mark.parametrize(
    "setup", [_camera_inside, _translucent, _clipped, _users_front_culling, _shadows]
)
def test_nothing_is_culled_where_a_back_face_could_show(make_plotter, setup):
    with pytest.warns(Warning) if setup is _camera_inside else contextlib.nullcontext():
        pl, actor, _ = _scene(make_plotter, _sphere(), setup=setup)
    assert pl.reflections[actor].culling.culled_draws == 0


def test_an_open_surface_is_drawn_whole(make_plotter):
    import warnings

    import pvenvmap

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", pvenvmap.ReflectionAccuracyWarning)
        pl, actor, _ = _scene(make_plotter, pv.Sphere().clip(normal="z"))
    assert pl.reflections[actor].checks.winding is None
    assert pl.reflections[actor].culling.culled_draws == 0


def _torus():
    # closed once its seam's points are merged; concave, and not star-shaped about its centre
    return pv.ParametricTorus(ringradius=0.8, crosssectionradius=0.3).clean()


def _torus_inside_out():
    torus = _torus()
    torus.points = -torus.points
    return torus


@pytest.mark.filterwarnings("ignore::pvenvmap.ReflectionAccuracyWarning")
@pytest.mark.parametrize("make_mesh", [_torus, _torus_inside_out])
def test_a_closed_concave_surface_is_culled_and_looks_the_same(
    make_plotter, monkeypatch, make_mesh
):
    culled, whole, draws = _with_and_without(make_plotter, monkeypatch, make_mesh)
    assert draws > 0
    np.testing.assert_array_equal(culled, whole)


def test_a_deformation_that_turns_it_inside_out_is_followed(make_plotter, monkeypatch):
    def frames(pl_mesh):
        pl, actor, first = _scene(make_plotter, pl_mesh)
        pl_mesh.points = -pl_mesh.points
        pl.render()
        return pl, actor, first, pl.screenshot()

    mesh = _sphere()
    pl, actor, first, turned = frames(mesh)
    culling = pl.reflections[actor].culling
    with monkeypatch.context() as patch:
        patch.setattr(face_culling.FaceCulling, "_face_to_cull", lambda self, checks: None)
        _, _, first_whole, turned_whole = frames(_sphere())
    np.testing.assert_array_equal(first, first_whole)
    np.testing.assert_array_equal(turned, turned_whole)
    assert culling.culled_draws > 0


@pytest.mark.parametrize("method", ["auto", "spheremap"])
def test_the_first_frame_culls_as_later_frames_do(make_plotter, method):
    """A vtkDataSetMapper makes its polygon mapper at its first render: the culling makes
    it before the reflector's first draw in the main view (``spheremap``), or leaves it to
    the rays drawn before it (``auto``: localized), so the first frame is the later frames'
    picture (a back face that wins a silhouette pixel's depth test by rounding is not drawn
    in either)."""
    pl = make_plotter(window_size=(160, 120))
    pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
    actor = pl.add_mesh(_sphere(), dynamic_reflection={"method": method}, smooth_shading=True)
    pl.camera_position = [(4, -4, 2.5), (0, 0, 0), (0, 0, 1)]
    first = pl.screenshot()
    culling = pl.reflections[actor].culling
    assert culling.culled_draws > 0, "the first frame culled"
    pl.camera.azimuth = 30.0
    pl.render()
    pl.camera.azimuth = 0.0
    pl.render()
    np.testing.assert_array_equal(pl.screenshot(), first)


def test_the_decision_is_kept_through_still_frames_and_follows_what_it_reads(make_plotter):
    import vtk

    pl, actor, _ = _scene(make_plotter, _sphere())
    culling = pl.reflections[actor].culling

    def culls_on_next_frame():
        before = culling.culled_draws
        pl.render()
        return culling.culled_draws > before

    assert culls_on_next_frame()  # a still frame: the kept decision still culls
    actor.prop.opacity = 0.5
    assert not culls_on_next_frame()
    actor.prop.opacity = 1.0
    assert culls_on_next_frame()
    plane = vtk.vtkPlane()
    plane.SetNormal(0, 0, -1)
    actor.mapper.AddClippingPlane(plane)
    assert not culls_on_next_frame()
    actor.mapper.RemoveAllClippingPlanes()
    assert culls_on_next_frame()
    pl.camera_position = [(0.1, -0.1, 0.05), (1, 0, 0), (0, 0, 1)]  # inside the mirror
    with pytest.warns(Warning):
        assert not culls_on_next_frame()

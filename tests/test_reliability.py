"""What ordinary scripts do: still cameras, odd meshes, removals, faults.

Every test here also fails on any VTK message, OpenGL error or stray Python
warning (conftest.py, pyproject.toml).
"""

from __future__ import annotations

import gc
import weakref

import numpy as np
import pytest
import pyvista as pv
import vtk

import pvenvmap
from pvenvmap.methods import ENVIRONMENT_METHODS as METHODS

SIZE = 160
BACKGROUND = (0.1, 0.55, 0.25)
LIGHTINGS = ("light kit", "three lights", "none")


def _frame(pl):
    pl.renderer.reset_camera_clipping_range()  # the camera was placed before the scene was
    pl.render()
    return pl.screenshot().astype(int)


def _still_camera_scene(*, method, lighting, reflect, hide_mirror=False):
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE), lighting=lighting)
    pl.background_color = BACKGROUND
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    pl.add_mesh(pv.Plane(center=(0, 0, -1.5), i_size=8, j_size=8), color="white")
    ball = pl.add_mesh(pv.Sphere(center=(0, 2.5, 0), radius=0.5), color="blue")
    options = {"method": method, "resolution": 64} if reflect else False
    mirror = pl.add_mesh(pv.Sphere(), color="gray", dynamic_reflection=options)
    mirror.visibility = not hide_mirror
    pl.camera_position = [(5, -5, 3), (0, 0, 0), (0, 0, 1)]
    return pl, ball


def _moving_frames(**scene):
    pl, ball = _still_camera_scene(**scene)
    images = []
    for step in range(4):
        ball.position = (0.4 * step, 0.0, 0.0)
        images.append(_frame(pl))
    pl.close()
    return images


@pytest.mark.parametrize("lighting", LIGHTINGS)
@pytest.mark.parametrize("method", METHODS)
def test_a_recapture_with_a_still_camera_leaves_the_rest_of_the_scene_as_it_is(method, lighting):
    """A moving object recaptures every frame; outside the mirror every frame
    must be what the same scene draws without any reflection."""
    reflective = _moving_frames(method=method, lighting=lighting, reflect=True)
    plain = _moving_frames(method=method, lighting=lighting, reflect=False)
    hidden = _moving_frames(method=method, lighting=lighting, reflect=False, hide_mirror=True)
    for step, (a, b, c) in enumerate(zip(reflective, plain, hidden, strict=True)):
        mirror = np.any(b != c, axis=2)
        # grow the mirror's silhouette by two pixels: its edge is shaded, not the scene
        for axis in (0, 1):
            mirror = mirror | np.roll(mirror, 1, axis) | np.roll(mirror, -1, axis)
            mirror = mirror | np.roll(mirror, 2, axis) | np.roll(mirror, -2, axis)
        outside = ~mirror
        changed = np.abs(a - b).max(axis=2)[outside]
        assert mirror.mean() > 0.05, "the mirror should be in view"
        assert np.count_nonzero(changed > 2) == 0, (
            f"frame {step}: {np.count_nonzero(changed > 2)} pixels outside the mirror differ "
            f"(up to {changed.max()}/255)"
        )


def test_a_subplot_beside_a_recapturing_reflector_is_left_as_it_is():
    def run(reflect):
        pl = pv.Plotter(off_screen=True, window_size=(2 * SIZE, SIZE), shape=(1, 2))
        balls = []
        for column in range(2):
            pl.subplot(0, column)
            pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
            balls.append(pl.add_mesh(pv.Sphere(center=(0, 2.5, 0), radius=0.5), color="blue"))
            pl.add_mesh(pv.Sphere(), dynamic_reflection=reflect and column == 0)
            pl.camera_position = [(5, -5, 3), (0, 0, 0), (0, 0, 1)]
        images = []
        for step in range(3):
            for ball in balls:
                ball.position = (0.4 * step, 0.0, 0.0)
            images.append(_frame(pl)[:, SIZE:])
        pl.close()
        return images

    for a, b in zip(run(True), run(False), strict=True):
        np.testing.assert_array_equal(a, b)


# -- what a reflector can be ----------------------------------------------------


def _sphere_with(state):
    mesh = pv.Sphere(theta_resolution=24, phi_resolution=24)
    kwargs = {}
    if state == "point scalars":
        mesh["height"] = mesh.points[:, 2]
        kwargs["scalars"] = "height"
    elif state == "cell scalars":
        mesh.cell_data["index"] = np.arange(mesh.n_cells, dtype=float)
        kwargs["scalars"] = "index"
    elif state == "rgb":
        mesh["colours"] = np.tile(np.array([[200, 40, 40]], np.uint8), (mesh.n_points, 1))
        kwargs.update(scalars="colours", rgb=True)
    elif state == "elevation":
        mesh = mesh.elevation()
    elif state == "texture":
        mesh = mesh.texture_map_to_sphere()
        kwargs["texture"] = pv.numpy_to_texture(np.full((4, 4, 3), 200, np.uint8))
    return mesh, kwargs


def _mesh_of_type(kind):
    sphere = pv.Sphere(theta_resolution=24, phi_resolution=24)
    if kind == "polys":
        return sphere
    if kind == "strips":
        return sphere.strip()
    if kind == "lines":
        return sphere.extract_all_edges()
    if kind == "verts":
        return pv.PolyData(sphere.points)
    if kind == "unstructured":
        return sphere.cast_to_unstructured_grid()
    if kind == "image":
        return pv.ImageData(dimensions=(4, 4, 4), spacing=(0.5, 0.5, 0.5), origin=(-0.75,) * 3)
    if kind == "algorithm":
        source = vtk.vtkSphereSource()
        source.SetThetaResolution(24)
        source.SetPhiResolution(24)
        return source
    if kind == "multiblock":
        return pv.MultiBlock([sphere])
    if kind == "points, no cells":
        cloud = pv.PolyData()
        cloud.points = sphere.points
        return cloud
    if kind == "inf points":
        sphere.points[0] = np.inf
        return sphere
    if kind == "unstructured, flat shading":
        # 3D cells: PyVista warns that extract_surface's default for them will change
        grid = pv.ImageData(dimensions=(4, 4, 4), spacing=(0.5, 0.5, 0.5), origin=(-0.75,) * 3)
        return grid.cast_to_unstructured_grid()
    raise AssertionError(kind)


def _plotter_state(pl):
    return (
        len(pl.renderer.actors),
        sorted(pl.scalar_bars.keys()),
        tuple(map(tuple, pl.camera_position)),
        len(pl.reflections),
    )


def _shows_the_environment(pl, actor):
    """Most of the reflector's pixels show the background or the red cube."""
    actor.visibility = False
    without = _frame(pl)
    actor.visibility = True
    with_it = _frame(pl)
    mask = np.any(with_it != without, axis=2)
    pixels = with_it[mask]
    background = np.all(np.abs(pixels - np.array(BACKGROUND) * 255) < 20, axis=1)
    red = (pixels[:, 0] > 150) & (pixels[:, 1] < 60) & (pixels[:, 2] < 60)
    return mask.sum() > 100 and np.mean(background | red) > 0.5


# behind the camera, filling most of what the mirror's centre sees
_RED_WALL = pv.Cube(center=(0, -6, 0), x_length=14, y_length=0.5, z_length=14)


def _environment_plotter():
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    pl.background_color = BACKGROUND
    pl.add_mesh(_RED_WALL, color="red", lighting=False)
    pl.camera_position = [(0, -4, 0), (0, 0, 0), (0, 0, 1)]
    return pl


@pytest.mark.parametrize(
    "state", ["none", "point scalars", "cell scalars", "rgb", "elevation", "texture"]
)
def test_a_reflector_reflects_whatever_its_mapper_is_given(state):
    pl = _environment_plotter()
    mesh, kwargs = _sphere_with(state)
    actor = pl.add_mesh(mesh, dynamic_reflection=True, **kwargs)
    assert _shows_the_environment(pl, actor)
    pl.close()


@pytest.mark.parametrize(
    ("kind", "error"),
    [
        ("polys", None),
        ("strips", None),
        ("unstructured", None),
        ("image", None),
        ("algorithm", None),
        ("lines", ValueError),
        ("verts", ValueError),
        ("multiblock", TypeError),
        ("points, no cells", ValueError),
        ("inf points", ValueError),
        ("unstructured, flat shading", None),
    ],
)
@pytest.mark.parametrize("scalars", [False, True])
def test_every_mesh_type_reflects_or_is_refused_leaving_the_plotter_as_it_was(kind, error, scalars):
    pl = _environment_plotter()
    pl.screenshot()
    mesh = _mesh_of_type(kind)
    kwargs = {}
    if scalars and kind not in ("algorithm", "multiblock"):
        mesh["values"] = np.arange(mesh.n_points, dtype=float)
        kwargs["scalars"] = "values"
    if kind == "unstructured, flat shading":
        # the mapper then draws the UnstructuredGrid itself: pvenvmap extracts its surface
        kwargs["smooth_shading"] = False
    before = _plotter_state(pl)
    if error is None:
        actor = pl.add_mesh(mesh, dynamic_reflection=True, **kwargs)
        assert _shows_the_environment(pl, actor)
    else:
        with pytest.raises(error, match=r"single mesh|needs a surface|needs surface cells|finite"):
            pl.add_mesh(mesh, dynamic_reflection=True, **kwargs)
        assert _plotter_state(pl) == before
        _frame(pl)  # and it still draws, without errors
    pl.close()


def test_an_empty_mesh_is_accepted_and_reflects_once_filled():
    """PyVista draws an empty mesh it smooth-shades (as a reflector is): so does
    pvenvmap, from the frame the mesh gets a surface."""
    pl = _environment_plotter()
    mesh = pv.PolyData()
    actor = pl.add_mesh(mesh, dynamic_reflection=True)
    _frame(pl)
    assert pl.reflections[actor].captures == 0
    mesh.copy_from(pv.Sphere())
    assert _shows_the_environment(pl, actor)
    pl.close()


def test_a_reflector_added_through_the_api_is_checked_before_anything_changes():
    pl = _environment_plotter()
    actor = pl.add_mesh(pv.Line())
    replacements = actor.GetShaderProperty().GetNumberOfShaderReplacements()
    with pytest.raises(ValueError, match="needs a surface"):
        pl.reflections.add(actor)
    assert actor not in pl.reflections
    assert actor.GetShaderProperty().GetNumberOfShaderReplacements() == replacements
    _frame(pl)
    pl.close()


# -- what happens to a reflector ---------------------------------------------------


def test_an_emptied_mesh_gets_its_reflection_back_when_refilled():
    pl = _environment_plotter()
    mesh = pv.Sphere()
    full = mesh.copy()
    actor = pl.add_mesh(mesh, dynamic_reflection=True)
    assert _shows_the_environment(pl, actor)
    mesh.copy_from(pv.PolyData())
    _frame(pl)
    _frame(pl)
    mesh.copy_from(full)
    assert _shows_the_environment(pl, actor)
    assert not pl.reflections.faults
    pl.close()


def test_no_lights_still_mirrors_and_a_light_added_back_keeps_it():
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE), lighting="none")
    pl.background_color = BACKGROUND
    pl.add_mesh(_RED_WALL, color="red", lighting=False)
    pl.camera_position = [(0, -4, 0), (0, 0, 0), (0, 0, 1)]
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"update": "always"})
    assert _shows_the_environment(pl, actor)
    pl.add_light(pv.Light(light_type="headlight"))
    assert _shows_the_environment(pl, actor)
    pl.remove_all_lights()
    assert _shows_the_environment(pl, actor)
    pl.close()


@pytest.mark.parametrize("method", ["spheremap", "cubemap"])
def test_removing_and_adding_the_same_actor_back_reflects_at_once(method):
    pl = _environment_plotter()
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": method})
    expected = _frame(pl)
    pl.reflections.remove(actor)
    _frame(pl)
    pl.reflections.add(actor, {"method": method})
    np.testing.assert_allclose(_frame(pl), expected, atol=2)
    pl.close()


@pytest.mark.parametrize("method", ["auto", "spheremap", "localized"])
def test_an_actor_removed_and_added_back_through_the_plotter_is_a_mirror_again(method):
    """What a Qt app toggling an actor does: ``remove_actor`` then ``add_actor``."""
    pl = _environment_plotter()
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": method})
    expected = _frame(pl)
    pl.remove_actor(actor, render=False)
    assert actor not in pl.reflections
    _frame(pl)
    pl.add_actor(actor)
    assert actor in pl.reflections
    assert pl.reflections[actor].options.method == method
    np.testing.assert_allclose(_frame(pl), expected, atol=2)
    pl.close()


def test_an_actor_whose_reflection_was_removed_comes_back_plain():
    """``plotter.reflections.remove`` ends the reflection for good, as it says."""
    pl = _environment_plotter()
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection=True)
    pl.reflections.remove(actor)
    pl.remove_actor(actor, render=False)
    pl.add_actor(actor)
    assert actor not in pl.reflections
    pl.close()


def test_a_removed_reflector_is_not_kept_alive_for_its_return():
    pl = _environment_plotter()
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection=True)
    _frame(pl)
    pl.remove_actor(actor, render=False)
    gone = weakref.ref(actor)
    del actor
    gc.collect()
    assert gone() is None
    _frame(pl)
    pl.close()


@pytest.mark.parametrize("method", ["spheremap", "cubemap"])
def test_time_slicing_shows_a_whole_map_from_the_first_frame(method):
    images = []
    for faces in (6, 1):
        pl = _environment_plotter()
        pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": method, "faces_per_frame": faces})
        images.append(_frame(pl))
        pl.close()
    np.testing.assert_array_equal(images[0], images[1])


def test_two_reflectors_one_with_texture_coordinates_draw_without_errors():
    pl = _environment_plotter()
    first = pl.add_mesh(pv.Sphere(center=(-2, 0, 0), radius=0.5), dynamic_reflection=True)
    second = pl.add_mesh(pv.Cube(center=(2, 0, 0)), dynamic_reflection=True)
    assert second.GetMapper().GetInput().GetPointData().GetTCoords() is not None
    _frame(pl)
    assert pl.reflections[first].captures == pl.reflections[second].captures == 1
    pl.close()


def test_edges_shown_on_a_reflector_stay_shown():
    counts = {}
    for edges in (False, True):
        pl = _environment_plotter()
        pl.add_mesh(pv.Sphere(), show_edges=edges, edge_color="yellow", dynamic_reflection=True)
        image = _frame(pl)
        yellow = (image[..., 0] > 200) & (image[..., 1] > 200) & (image[..., 2] < 80)
        counts[edges] = int(yellow.sum())
        pl.close()
    assert counts[False] == 0 and counts[True] > 500


@pytest.mark.parametrize("shading", [{}, {"smooth_shading": False}])
def test_a_flat_face_reflects_like_a_flat_mirror(shading):
    """A box's front face, seen in parallel projection, reflects one direction
    everywhere: one colour, unless its normals were averaged into its edges."""
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    pl.background_color = BACKGROUND
    pl.add_mesh(_RED_WALL, color="red", lighting=False)
    box = pl.add_mesh(pv.Cube(), dynamic_reflection={"method": "cubemap"}, **shading)
    pl.camera_position = [(0, -5, 0), (0, 0, 0), (0, 0, 1)]
    pl.enable_parallel_projection()
    pl.camera.parallel_scale = 1.0
    image = _frame(pl)
    face = image[40:120, 40:120].reshape(-1, 3)
    assert np.abs(face - face.mean(axis=0)).max() < 4
    assert face.mean(axis=0)[0] > 150  # and that colour is the red sphere's
    assert pl.reflections[box].method.variant.point_normals is shading.get("smooth_shading", True)
    pl.close()


def test_the_per_vertex_method_refuses_flat_shading_clearly():
    pl = _environment_plotter()
    before = _plotter_state(pl)
    with pytest.raises(ValueError, match=r"spheremap_vertex.*point normals"):
        pl.add_mesh(
            pv.Sphere(), smooth_shading=False, dynamic_reflection={"method": "spheremap_vertex"}
        )
    assert _plotter_state(pl) == before
    pl.close()


def test_removed_reflectors_are_released_before_any_render():
    pl = _environment_plotter()
    alive = weakref.WeakSet()
    for _ in range(20):
        actor = pl.add_mesh(pv.Sphere(), dynamic_reflection=True)
        alive.add(pl.reflections[actor])
        pl.remove_actor(actor)
    gc.collect()
    assert len(pl.reflections._items) == 0
    assert len(alive) == 0
    pl.close()


def test_a_deformed_reflector_is_not_rechecked_for_concavity_while_it_stays_convex(
    monkeypatch,
):
    pl = _environment_plotter()
    mesh = pv.Sphere()
    actor = pl.add_mesh(mesh, dynamic_reflection={"method": "spheremap"})
    reflection = pl.reflections[actor]
    checks = []
    full_check = type(reflection.checks).check_shape
    monkeypatch.setattr(
        type(reflection.checks),
        "check_shape",
        lambda self, **kw: checks.append(1) or full_check(self, **kw),
    )
    original = mesh.points.copy()
    for step in range(5):  # a breathing sphere: convex throughout
        mesh.points = original * (1.0 + 0.05 * step)
        _frame(pl)
    assert checks == []
    # a dent makes it concave: the pre-test sends it to the full check, which warns
    dented = original.copy()
    dented[original[:, 2] > 0.3] *= [1.0, 1.0, -0.2]
    with pytest.warns(pvenvmap.ReflectionAccuracyWarning, match="concave"):
        mesh.points = dented
        _frame(pl)
    assert checks == [1]
    pl.close()


@pytest.mark.parametrize(
    "mesh",
    [
        pv.Sphere(center=(1000.0, -2000.0, 500.0)),
        pv.Sphere().remove_cells([0, 1]),
        pv.Sphere(theta_resolution=40, phi_resolution=40).clip("z", value=-0.9),
    ],
    ids=["far from the origin", "two cells removed", "open at its base"],
)
def test_convex_reflectors_raise_no_concavity_warning(mesh):
    pl = _environment_plotter()
    pl.add_mesh(mesh, dynamic_reflection=True)  # any warning fails the test
    _frame(pl)
    pl.close()


@pytest.mark.parametrize(
    ("mesh", "casts", "concave"),
    [
        (pv.Sphere(theta_resolution=200, phi_resolution=100), False, False),
        (pv.Sphere().scale([2.0, 1.0, 0.5]), False, False),  # an ellipsoid
        (pv.ParametricTorus(), True, True),
        (pv.Sphere().remove_cells([0, 1]), True, False),  # open: seen from both sides
    ],
    ids=["sphere", "ellipsoid", "torus", "open sphere"],
)
def test_only_a_surface_not_seen_convex_casts_rays_at_itself(monkeypatch, mesh, casts, concave):
    """A closed convex reflector never sees itself: its shape check builds no cell locator
    (0.12 s of a million-triangle sphere's add_mesh); anything else is cast as before."""
    from pvenvmap.render import actor_data

    built = []
    caster = actor_data.ray_caster
    monkeypatch.setattr(actor_data, "ray_caster", lambda s: built.append(1) or caster(s))
    pl = _environment_plotter()
    actor = pl.add_mesh(mesh, dynamic_reflection=True)
    _frame(pl)
    checks = pl.reflections[actor].checks
    seen, closed, found_concave = checks.self_seen, checks.closed, checks.concave
    pl.close()
    assert bool(built) == casts
    assert found_concave == concave
    if not casts:
        assert seen == 0.0 and closed


def test_degenerate_triangles_raise_no_numpy_warnings():
    sphere = pv.Sphere()
    points = np.vstack([sphere.points, [[0.0, 0.0, 2.0]] * 3])
    n = sphere.n_points
    faces = np.hstack([sphere.faces, [3, n, n + 1, n + 2], [3, 0, 0, 1]])
    pl = _environment_plotter()
    pl.add_mesh(pv.PolyData(points, faces), dynamic_reflection=True)
    _frame(pl)
    pl.close()


def test_the_suite_catches_an_opengl_error_left_by_a_frame(fail_on_gl_errors, capfd):
    """The fixtures that fail tests on GL errors do see them: glGetError after a frame,
    and Mesa's own report (which also sees errors VTK drains inside a frame)."""
    import ctypes

    pl = pv.Plotter(off_screen=True, window_size=(32, 32))
    pl.add_mesh(pv.Sphere())
    gl = ctypes.CDLL("libOpenGL.so.0")
    pl.renderer.AddObserver("EndEvent", lambda *_: gl.glEnable(0xFFFF))  # GL_INVALID_ENUM
    pl.screenshot()
    pl.close()
    assert any("0x0500" in error for error in fail_on_gl_errors)
    fail_on_gl_errors.clear()
    # read here, it is not seen by fail_on_mesa_errors after the test
    assert "Mesa: User error: GL_INVALID_ENUM" in capfd.readouterr().err


def test_removing_one_reflector_leaves_the_other_drawing():
    """Taking a prop out of a capture renderer must not free what the main view
    still draws (VTK's RemoveViewProp releases a prop's GPU data)."""
    pl = _environment_plotter()
    kept = pl.add_mesh(pv.Sphere(center=(-0.8, 0, 0), radius=0.3), dynamic_reflection=True)
    gone = pl.add_mesh(pv.Sphere(center=(0.8, 0, 0), radius=0.3), dynamic_reflection=True)
    _frame(pl)
    pl.remove_actor(gone)
    assert _shows_the_environment(pl, kept)  # and no GL error (the fixture checks)
    pl.close()


def test_the_soak_script_runs_clean_in_short():
    import json
    import pathlib
    import subprocess
    import sys

    script = pathlib.Path(__file__).parents[1] / "benchmarks" / "soak.py"
    result = subprocess.run(
        [sys.executable, str(script), "--frames", "20"],
        capture_output=True,
        text=True,
        timeout=300,
        check=True,
    )
    report = json.loads(result.stdout)
    for phase in ("still", "orbit", "cycles", "cycles_unrendered"):
        assert report[phase]["gl_errors"] == 0, phase
        assert report[phase]["reflections_alive"] == 0, phase
        assert report[phase]["memory_growth_mb"] < 50, phase
    assert report["reflections_alive_after_close"] == 0


def _tiled_scene(method):
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    pl.add_mesh(pv.Sphere(center=(0, 3, 0), radius=0.5), color="blue")
    flat = method == "planar"
    mirror = pv.Plane(center=(0, 0, -1), i_size=5, j_size=5) if flat else pv.Sphere()
    actor = pl.add_mesh(mirror, dynamic_reflection={"method": method})
    pl.camera_position = [(5, -5, 3), (0, 0, 0), (0, 0, 1)]
    return pl, pl.reflections[actor]


@pytest.mark.parametrize("method", ["auto", "spheremap", "cubemap", "localized"])
def test_a_scaled_screenshot_reuses_the_map(method):
    """``screenshot(scale=2)`` renders tile by tile; an environment map does not depend on
    the tile, so nothing is recaptured, and the big image is the small one, finer."""
    pl, reflection = _tiled_scene(method)
    small = pl.screenshot().astype(int)
    captures, views = reflection.captures, reflection.faces_rendered
    big = pl.screenshot(scale=2).astype(int)
    assert (reflection.captures, reflection.faces_rendered) == (captures, views)
    pl.render()
    assert reflection.captures == captures
    pl.close()
    assert big.shape == (2 * SIZE, 2 * SIZE, 3)
    halved = big.reshape(SIZE, 2, SIZE, 2, 3).mean(axis=(1, 3))
    # edges resample differently; the picture is the same
    assert np.mean(np.abs(halved - small).max(axis=2) > 40) < 0.03


def test_a_scaled_screenshot_of_a_planar_mirror_renders_it_once_per_tile_at_most():
    """The planar mirror's view depends on the tile's projection: once per tile."""
    pl, reflection = _tiled_scene("planar")
    small = pl.screenshot().astype(int)
    renders = []
    tag = pl.renderer.AddObserver("StartEvent", lambda *_: renders.append(1))
    captures = reflection.captures
    big = pl.screenshot(scale=2).astype(int)
    pl.renderer.RemoveObserver(tag)
    assert reflection.captures - captures <= len(renders)
    pl.close()
    halved = big.reshape(SIZE, 2, SIZE, 2, 3).mean(axis=(1, 3))
    assert np.mean(np.abs(halved - small).max(axis=2) > 40) < 0.03


def test_a_deformation_to_inf_is_reported_once_and_the_last_map_stays():
    pl = _environment_plotter()
    mesh = pv.Sphere()
    actor = pl.add_mesh(mesh, dynamic_reflection=True, name="mirror")
    assert _shows_the_environment(pl, actor)
    good = mesh.points.copy()
    mesh.points[0] = np.nan
    with pytest.warns(RuntimeWarning, match="'mirror' could not be updated.*finite") as caught:
        _frame(pl)
        _frame(pl)
    assert len(caught) == 1
    assert "actor 'mirror'" in pl.reflections.faults
    mesh.points[:] = good
    _frame(pl)
    assert not pl.reflections.faults
    pl.close()


def test_a_tube_with_its_own_normals_reflects():
    """A tube names its point normals "TubeNormals"; with smooth_shading=True they are the
    ones VTK shades with, and the shape check used them (it recomputed and failed)."""
    points = np.column_stack(
        [np.linspace(-1, 1, 30), 0.3 * np.sin(np.linspace(0, 6, 30)), 0 * np.zeros(30)]
    )
    tube = pv.lines_from_points(points).tube(radius=0.3)
    assert "TubeNormals" in tube.point_data
    pl = _environment_plotter()
    actor = pl.add_mesh(tube, smooth_shading=True, dynamic_reflection=True)
    assert _shows_the_environment(pl, actor)
    pl.close()


@pytest.mark.parametrize("style", ["wireframe", "points"])
@pytest.mark.parametrize("method", ["spheremap", "localized"])
def test_a_wire_or_point_mirror_stays_visible_and_reflects(style, method):
    """At full reflectivity a wire reflecting the background is the background: wires and
    points keep half their own colour."""

    def shot(reflect):
        pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
        pl.background_color = "white"
        pl.add_mesh(pv.Cube(center=(0, -4, 0), x_length=8, z_length=8), color="red", lighting=False)
        options = {"method": method} if reflect else False
        pl.add_mesh(
            pv.Sphere(), style=style, color="black", point_size=3, dynamic_reflection=options
        )
        pl.camera_position = [(0, -3, 0), (0, 0, 0), (0, 0, 1)]
        image = pl.screenshot().astype(int)
        pl.close()
        return image

    plain, mirror = shot(False), shot(True)
    drawn = plain.min(axis=2) < 200
    visible = mirror.min(axis=2) < 200
    assert visible.sum() > 0.6 * drawn.sum(), (visible.sum(), drawn.sum())
    # the wires at the centre reflect the red wall behind the camera: redder than grey
    centre = mirror[SIZE // 2 - 8 : SIZE // 2 + 8, SIZE // 2 - 8 : SIZE // 2 + 8][
        visible[SIZE // 2 - 8 : SIZE // 2 + 8, SIZE // 2 - 8 : SIZE // 2 + 8]
    ]
    assert (centre[:, 0] - centre[:, 1]).mean() > 30


def test_a_large_mesh_is_smooth_shaded_without_splitting_its_edges():
    """Splitting costs ~0.45 s for a million triangles, on every frame it deforms."""
    from pvenvmap.plotter import SPLIT_EDGES_UP_TO

    pl = _environment_plotter()
    small = pl.add_mesh(pv.Cube(center=(0, 0, 2)), dynamic_reflection=True)
    big_mesh = pv.Sphere(theta_resolution=400, phi_resolution=200)
    assert big_mesh.n_cells > SPLIT_EDGES_UP_TO
    big = pl.add_mesh(big_mesh, dynamic_reflection=True)
    pl.screenshot()
    # a cube's 8 corners split into 24 points; the big sphere keeps its points
    assert small.mapper.dataset.n_points == 24
    assert big.mapper.dataset.n_points == big_mesh.n_points
    assert big.prop.interpolation.name != "FLAT"
    pl.close()


def test_the_readme_names_attributes_a_reflection_has():
    """Every ``plotter.reflections[actor].NAME`` the README mentions exists."""
    import re
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    paths = set(re.findall(r"plotter\.reflections\[actor\]((?:\.\w+)+)", readme))
    assert paths
    pl = _environment_plotter()
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection=True)
    reflection = pl.reflections[actor]
    for path in sorted(paths):
        value = reflection
        for name in path.strip(".").split("."):
            assert hasattr(value, name), f"README: plotter.reflections[actor]{path}"
            value = getattr(value, name)
    pl.close()

"""The user-facing API: the keyword, its options, its lifecycle."""

from __future__ import annotations

import inspect

import numpy as np
import pytest
import pyvista as pv

import pvenvmap
from pvenvmap.options import ReflectionOptions, parse_options


def test_add_mesh_signature_and_docstring_are_honest():
    signature = inspect.signature(pv.Plotter.add_mesh)
    param = signature.parameters["dynamic_reflection"]
    assert param.kind is inspect.Parameter.KEYWORD_ONLY
    assert param.default is False
    assert "dynamic_reflection : bool | dict" in pv.Plotter.add_mesh.__doc__
    # the original parameters are all still there
    original = inspect.signature(pv.Plotter.add_mesh.__pvenvmap_original__)
    assert set(original.parameters) < set(signature.parameters)


def test_enable_is_idempotent_and_disable_restores():
    patched = pv.Plotter.add_mesh
    pvenvmap.enable()
    assert pv.Plotter.add_mesh is patched
    pvenvmap.disable()
    try:
        assert "dynamic_reflection" not in inspect.signature(pv.Plotter.add_mesh).parameters
    finally:
        pvenvmap.enable()
    assert "dynamic_reflection" in inspect.signature(pv.Plotter.add_mesh).parameters


@pytest.mark.parametrize(
    ("value", "error", "match"),
    [
        ("yes", TypeError, "dynamic_reflection must be a bool"),
        ({"method": "raytrace"}, ValueError, "'method' must be one of"),
        ({"method": 3}, TypeError, "'method' must be a str"),
        ({"resolution": 3}, ValueError, "'resolution' must be an int from 8"),
        ({"resolution": 64.0}, TypeError, "'resolution' must be an int"),
        ({"resolution": True}, TypeError, "'resolution'"),
        ({"update": "sometimes"}, ValueError, "'update' must be one of"),
        ({"reflectivity": 1.5}, ValueError, "'reflectivity' must be in"),
        ({"faces_per_frame": 0}, ValueError, "'faces_per_frame'"),
        ({"colour": 1}, ValueError, "unknown dynamic_reflection option"),
        ({"seam_fix": 1}, TypeError, "'seam_fix' must be a bool"),
    ],
)
def test_bad_options_raise_naming_the_option(value, error, match):
    with pytest.raises(error, match=match):
        parse_options(value)
    pl = pv.Plotter(off_screen=True)
    with pytest.raises(error, match=match):
        pl.add_mesh(pv.Sphere(), dynamic_reflection=value)
    assert len(pl.renderer.actors) == 0  # nothing half-added
    pl.close()


def test_options_forms():
    assert parse_options(True) == ReflectionOptions()
    assert parse_options(False) is None
    assert parse_options({"method": "cubemap"}).method == "cubemap"
    options = ReflectionOptions(resolution=64)
    assert parse_options(options) is options


def test_plain_add_mesh_is_untouched(plotter):
    actor = plotter.add_mesh(pv.Sphere())
    assert actor not in plotter.reflections
    assert len(plotter.reflections) == 0


def test_remove_actor_and_close_release_everything():
    pl = pv.Plotter(off_screen=True, window_size=(120, 120))
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": "spheremap"})
    pl.screenshot()
    reflection = pl.reflections[actor]
    assert set(reflection.images()) == {"atlas", "sphere_map"}
    assert actor.GetShaderProperty().GetNumberOfShaderReplacements() > 0
    assert pl.renderer.HasObserver("StartEvent")
    pl.remove_actor(actor)
    assert actor not in pl.reflections
    assert reflection.images() == {}
    assert actor.GetShaderProperty().GetNumberOfShaderReplacements() == 0
    assert not pl.renderer.HasObserver("StartEvent")
    pl.render()  # still renders fine without it

    other = pl.add_mesh(pv.Sphere(center=(0, 0, 2)), dynamic_reflection={"method": "cubemap"})
    pl.render()
    pl.screenshot()
    kept = pl.reflections[other]
    pl.close()
    assert kept.images() == {}
    assert other.GetShaderProperty().GetNumberOfShaderReplacements() == 0


def test_reflection_is_not_a_black_image(plotter):
    plotter.background_color = (0.2, 0.3, 0.4)
    plotter.add_mesh(pv.Cube(center=(3, 0, 0)), color="red", lighting=False)
    plotter.add_mesh(pv.Sphere(), dynamic_reflection=True)
    plotter.camera_position = [(0, -4, 0), (0, 0, 0), (0, 0, 1)]
    image = plotter.screenshot()
    centre = image[90:110, 90:110].reshape(-1, 3)
    # the mirror shows the background colour straight back, not black
    assert np.allclose(centre.mean(axis=0), [0.2 * 255, 0.3 * 255, 0.4 * 255], atol=6)


def test_no_recapture_when_nothing_changed(plotter):
    plotter.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    actor = plotter.add_mesh(pv.Sphere(), dynamic_reflection=True)
    plotter.screenshot()
    reflection = plotter.reflections[actor]
    before = reflection.captures
    for _ in range(3):
        plotter.render()
    assert reflection.captures == before
    plotter.reflections.request_update()
    plotter.render()
    assert reflection.captures == before + 1


def test_time_slicing_spreads_faces_over_frames(plotter):
    plotter.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    actor = plotter.add_mesh(
        pv.Sphere(), dynamic_reflection={"faces_per_frame": 2, "update": "always"}
    )
    plotter.screenshot()
    reflection = plotter.reflections[actor]
    # the first map is made whole: until then there is none to show
    assert reflection.faces_rendered == 6 and reflection.captures == 1
    plotter.render()
    assert reflection.faces_rendered == 8 and reflection.captures == 1
    plotter.render()
    plotter.render()
    assert reflection.faces_rendered == 12 and reflection.captures == 2


def test_faces_larger_than_the_window_render_at_the_size_asked(recwarn):
    pl = pv.Plotter(off_screen=True, window_size=(100, 80))
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"resolution": 512})
    pl.screenshot()
    reflection = pl.reflections[actor]
    assert reflection.face_size == 512 and reflection.images()["atlas"].shape == (1024, 1536, 3)
    assert not recwarn.list
    pl.close()


def test_subclasses_and_subplots():
    class MyPlotter(pv.Plotter):
        pass

    pl = MyPlotter(off_screen=True, shape=(1, 2), window_size=(240, 120))
    pl.subplot(0, 1)
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red", lighting=False)
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"resolution": 32})
    pl.subplot(0, 0)
    pl.add_mesh(pv.Cone())
    image = pl.screenshot()
    reflection = pl.reflections[actor]
    assert reflection.renderer is pl.renderers[1]
    assert reflection.captures == 1
    # the left subplot's cone is not in the right subplot's reflection
    assert len(reflection.drawn_props) == 1
    assert image.shape == (120, 240, 3)
    pl.close()


def test_an_error_while_rendering_is_reported_once_and_the_reflection_recovers(monkeypatch):
    pl = pv.Plotter(off_screen=True, window_size=(100, 100))
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"update": "always"}, name="mirror")
    pl.screenshot()
    reflection = pl.reflections[actor]
    working = pvenvmap.DynamicReflection.on_render

    def broken(self, others=(), prop_keys=None, budget=None):
        raise RuntimeError("capture failed")

    monkeypatch.setattr(pvenvmap.DynamicReflection, "on_render", broken)
    with pytest.warns(RuntimeWarning, match="'mirror' could not be updated.*capture failed") as rec:
        image = pl.screenshot()
        pl.render()
        pl.render()
    assert len(rec) == 1  # once per cause, not once per frame
    assert rec[0].filename == __file__  # names the user's line, not pyvista's
    assert actor in pl.reflections and "capture failed" in pl.reflections.faults["actor 'mirror'"]
    assert image.shape == (100, 100, 3)
    captures = reflection.captures
    monkeypatch.setattr(pvenvmap.DynamicReflection, "on_render", working)
    pl.render()
    assert reflection.captures == captures + 1 and not pl.reflections.faults
    pl.close()


def test_an_error_drawing_from_the_last_frame_is_reported_once_too(monkeypatch):
    """The step just before the main view (localized's screen cache) shares the report:
    it warned on every frame, since the update before it succeeded and cleared the fault."""
    pl = pv.Plotter(off_screen=True, window_size=(100, 100))
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection=True, name="mirror")
    pl.screenshot()
    working = pvenvmap.DynamicReflection.before_main_view

    def broken(self, *, still):
        raise RuntimeError("cache failed")

    monkeypatch.setattr(pvenvmap.DynamicReflection, "before_main_view", broken)
    with pytest.warns(RuntimeWarning, match="'mirror' could not be updated.*cache failed") as rec:
        for _ in range(3):
            pl.render()
    assert len(rec) == 1
    assert "cache failed" in pl.reflections.faults["actor 'mirror'"]
    monkeypatch.setattr(pvenvmap.DynamicReflection, "before_main_view", working)
    pl.render()
    assert not pl.reflections.faults and actor in pl.reflections
    pl.close()


def test_reflectors_in_two_subplots_each_capture_their_own_renderer(room, make_plotter):
    from pvenvmap.tools import scenes

    SIZE, HALF = room.size, room.half
    pl = make_plotter(shape=(1, 2), window_size=(2 * SIZE, SIZE))
    pl.background_color = (0.0, 0.0, 0.0)
    actors = []
    for column, method in enumerate(("spheremap", "cubemap")):
        pl.subplot(0, column)
        scenes.add_room(pl, half_size=HALF)
        sphere = pv.Sphere(radius=1.0, theta_resolution=90, phi_resolution=90)
        # faces larger than the subplot and than the window's height
        actors.append(pl.add_mesh(sphere, dynamic_reflection={"resolution": 256, "method": method}))
        pl.camera_position = [(0.5, -3.5, 3.0), (0, 0, 0), (0, 0, 1)]
    image = pl.screenshot()
    assert [pl.reflections[a].captures for a in actors] == [1, 1]
    for column, actor in enumerate(actors):
        pl.subplot(0, column)
        half = image[:, column * SIZE : (column + 1) * SIZE]
        fraction, _ = room.match(pl, actor, image=half)
        assert fraction > 0.985
    pl.close()


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["bench", "--window", "12"], "expected WIDTHxHEIGHT"),
        (["bench", "--window", "4x4"], "16 to 8192"),
        (["demo", "--output", "/nonexistent-folder/x.png"], "no writable folder"),
        (["demo", "--output", "x.xyz"], "not an image file name"),
        (["demo", "--output", "/proc/pvenvmap-demo.png"], "no writable folder"),
        (["demo", "--gif", "orbit.png"], "ends in .gif"),
        (["chart", "--output-dir", __file__ + "/sub"], "--output-dir"),
        (["chart", "--replot", __file__], "not a readable chart.json"),
    ],
)
def test_the_command_line_refuses_bad_arguments_before_doing_any_work(argv, message, capfd):
    from pvenvmap.tools.cli import main

    with pytest.raises(SystemExit) as exit_info:
        main(argv)
    assert exit_info.value.code == 2
    assert message in capfd.readouterr().err


def test_the_command_line_has_a_version_and_runs_as_a_module():
    import subprocess
    import sys

    result = subprocess.run(
        [sys.executable, "-m", "pvenvmap", "--version"], capture_output=True, text=True, check=True
    )
    assert result.stdout.strip() == f"pvenvmap {pvenvmap.__version__}"


def test_a_client_side_jupyter_backend_gets_one_clear_warning(make_plotter, monkeypatch):
    """vtk.js cannot run the shader replacements: say so, rather than show a plain surface."""
    pl = make_plotter()
    monkeypatch.setattr(pl, "notebook", True)
    # the theme's setter wants trame installed for "client"; the value is what matters here
    monkeypatch.setattr(pv.global_theme, "_jupyter_backend", "client")
    with pytest.warns(pvenvmap.ClientSideRenderingWarning, match="vtk.js"):
        pl.add_mesh(pv.Sphere(), dynamic_reflection=True)
    monkeypatch.setattr(pv.global_theme, "_jupyter_backend", "static")
    pl.add_mesh(pv.Sphere(center=(3, 0, 0)), dynamic_reflection=True)  # server side: silent


def test_showing_with_a_client_side_backend_warns(make_plotter):
    import warnings

    pl = make_plotter()
    pl.add_mesh(pv.Sphere(), dynamic_reflection=True)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        pl.show(jupyter_backend="html", auto_close=False)  # outside Jupyter PyVista ignores it
    assert [w for w in caught if issubclass(w.category, pvenvmap.ClientSideRenderingWarning)]

"""A method is one registered class: adding one touches nothing shared."""

from __future__ import annotations

from typing import ClassVar

import numpy as np
import pytest
import pyvista as pv

import pvenvmap
from pvenvmap import methods
from pvenvmap.methods.base import CaptureJob, Method


class BackgroundMethod(Method):
    """A toy method: the reflector shows the background colour its last capture saw.

    Two views per capture, so time slicing has something to spread.
    """

    name: ClassVar[str] = "test_background"
    views: ClassVar[int] = 2

    def __init__(self, renderer, actor, options) -> None:
        super().__init__(renderer, actor, options)
        self.rendered: list[list[int]] = []
        self.finished = 0

    def install(self, data) -> None:
        self.actor.GetProperty().LightingOff()

    def render_views(self, job: CaptureJob, views: list[int]) -> None:
        self.rendered.append(list(views))
        self._seen = job.background

    def finish(self, job: CaptureJob) -> None:
        self.finished += 1
        self.actor.GetProperty().SetColor(*self._seen)

    @property
    def views_rendered(self) -> int:
        return sum(len(v) for v in self.rendered)

    def release(self) -> None:
        self.actor.GetProperty().LightingOn()


@pytest.fixture
def background_method():
    methods.register(BackgroundMethod)
    yield BackgroundMethod
    methods.unregister(BackgroundMethod.name)


def test_a_registered_method_is_drawn_through_add_mesh(background_method, make_plotter, frame):
    pl = make_plotter(window_size=(100, 100))
    pl.background_color = (0.2, 0.4, 0.6)
    actor = pl.add_mesh(
        pv.Sphere(),
        dynamic_reflection={"method": "test_background", "faces_per_frame": 1, "update": "always"},
    )
    reflection = pl.reflections[actor]
    image = frame(pl)
    assert isinstance(reflection.method, BackgroundMethod)
    # the first capture is whole; later ones are sliced one view a frame
    assert reflection.method.rendered == [[0, 1]] and reflection.captures == 1
    np.testing.assert_allclose(image[50, 50], [51, 102, 153], atol=2)
    pl.background_color = (0.8, 0.1, 0.1)
    frame(pl)
    assert reflection.method.rendered[-1] == [0] and reflection.captures == 1
    image = frame(pl)
    assert reflection.method.rendered[-1] == [1] and reflection.captures == 2
    np.testing.assert_allclose(image[50, 50], [204, 26, 26], atol=2)
    assert reflection.faces_rendered == 4


def test_methods_are_named_and_unknown_names_are_refused():
    assert pvenvmap.METHODS == (
        "spheremap",
        "spheremap_vertex",
        "cubemap",
        "pbr_static",
        "planar",
        "localized",
    )
    assert "planar" not in methods.ENVIRONMENT_METHODS
    for name in pvenvmap.METHODS:
        cls = methods.get(name)
        assert cls.name == name
        assert cls.__module__ == f"pvenvmap.methods.{name}"  # one module per method
    with pytest.raises(ValueError, match="no reflection method 'mirror'"):
        methods.get("mirror")
    with pytest.raises(ValueError, match="must be one of"):
        pvenvmap.ReflectionOptions(method="test_background")  # not registered here


def test_a_name_cannot_be_taken_twice_and_only_methods_register():
    class Impostor(Method):
        name = "cubemap"

    with pytest.raises(ValueError, match="already registered"):
        methods.register(Impostor)
    with pytest.raises(TypeError, match="must subclass"):
        methods.register(object)
    with pytest.raises(ValueError, match="needs a name"):
        methods.register(type("Nameless", (Method,), {}))


def test_the_shared_reflection_asks_its_method_not_which_it_is(make_plotter):
    pl = make_plotter()
    actors = {
        name: pl.add_mesh(pv.Sphere(center=(3 * i, 0, 0)), dynamic_reflection={"method": name})
        for i, name in enumerate(methods.ENVIRONMENT_METHODS)
    }
    for name, actor in actors.items():
        reflection = pl.reflections[actor]
        assert reflection.method.name == name
        assert reflection.view_dependent is methods.get(name).view_dependent
    views = [methods.get(n).view_dependent for n in pvenvmap.METHODS]
    assert views == [True, True, False, False, True, False]


@pytest.mark.parametrize(
    ("name", "mesh"),
    [(m, pv.Sphere()) for m in methods.ENVIRONMENT_METHODS] + [("planar", pv.Plane())],
)
def test_removing_a_reflection_leaves_no_shader_code_or_uniform_behind(make_plotter, name, mesh):
    pl = make_plotter()
    pl.add_mesh(pv.Cube(center=(3, 0, 1)), color="red")
    actor = pl.add_mesh(mesh, dynamic_reflection={"method": name})
    pl.screenshot()
    pl.remove_actor(actor)
    shader = actor.GetShaderProperty()
    assert shader.GetNumberOfShaderReplacements() == 0
    assert shader.GetVertexCustomUniforms().GetNumberOfUniforms() == 0
    assert shader.GetFragmentCustomUniforms().GetNumberOfUniforms() == 0

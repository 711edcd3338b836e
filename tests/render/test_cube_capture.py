"""A capture's faces that nothing can show in are left the background, not drawn."""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

import pvenvmap  # noqa: F401  (dynamic_reflection=)
from pvenvmap.geometry import cube

pytestmark = pytest.mark.filterwarnings("ignore::pvenvmap.ReflectionAccuracyWarning")


def _scene(options):
    pl = pv.Plotter(off_screen=True, window_size=(240, 180))
    try:
        pl.add_mesh(pv.Cube(center=(3.0, 0.5, 0.2)), color="red")
        pl.add_mesh(pv.Cone(center=(0.0, 0.0, 2.5), direction=(0, 0, 1)), color="gold")
        mirror = pl.add_mesh(pv.Sphere(), dynamic_reflection=options)
        pl.camera_position = [(2.0, -4.0, 1.5), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
        pl.camera.azimuth += 30.0  # faces turned with the view, not along the axes
        image = pl.screenshot()
        method = pl.reflections[mirror].method
        captures = [
            getattr(method, name)
            for name in ("capture", "back_capture", "shell_capture")
            if hasattr(method, name)
        ]
        return image, sum(c.faces_empty for c in captures), sum(c.faces_rendered for c in captures)
    finally:
        pl.close()


@pytest.mark.parametrize("options", [True, {"method": "spheremap"}, {"method": "cubemap"}])
def test_faces_nothing_reaches_are_the_background_a_drawn_face_would_be(options, monkeypatch):
    """A cube to one side and a cone above: most faces of each capture see neither, and
    are left as the capture's clear left them; the picture is the one drawn with every
    face rendered."""
    image, empty, faces = _scene(options)
    assert 0 < empty < faces
    monkeypatch.setattr(
        cube,
        "faces_meet_boxes",
        lambda apex, frames, scale, bounds: np.ones((6, len(bounds)), bool),
    )
    every_face, none_empty, _ = _scene(options)
    assert none_empty == 0
    np.testing.assert_array_equal(image, every_face)

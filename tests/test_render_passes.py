"""Render passes beside a mirror: shadows, ambient occlusion, anti-aliasing, eye-dome lighting.

The passes put their own code at VTK's lighting tag of every actor's shader: a shadow map's
bake writes the light's depth there, SSAO the fragment's position and normal.  A mirror's
own code must leave them what they wrote: the scene outside the mirror is the same as with
a plain sphere in its place, pixel for pixel.
"""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

import pvenvmap  # noqa: F401  (dynamic_reflection=)

# spheremap beside objects this near warns that it misplaces them: it is drawn all the same
pytestmark = pytest.mark.filterwarnings("ignore::pvenvmap.ReflectionAccuracyWarning")
SIZE = (300, 240)
CAMERA = [(5.0, -5.0, 3.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
PASSES = {
    "shadows": lambda pl: pl.enable_shadows(),
    "ssao": lambda pl: pl.enable_ssao(),
    "ssaa": lambda pl: pl.enable_anti_aliasing("ssaa"),
    "eye dome": lambda pl: pl.enable_eye_dome_lighting(),
}


def _frames(enable, reflection):
    pl = pv.Plotter(off_screen=True, window_size=SIZE)
    pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
    pl.add_mesh(pv.Plane(center=(0, 0, -1.2), i_size=8, j_size=8), color="white")
    sphere = pv.Sphere(radius=1.0, theta_resolution=60, phi_resolution=60)
    pl.add_mesh(sphere, color="lightblue", dynamic_reflection=reflection)
    pl.camera_position = CAMERA
    enable(pl)
    first = pl.screenshot().astype(int)
    pl.render()  # a still frame: nothing captured, the same picture
    still = pl.screenshot().astype(int)
    pl.close()
    return first, still


def _outside_the_mirror():
    pl = pv.Plotter(off_screen=True, window_size=SIZE)
    pl.background_color = "black"
    sphere = pv.Sphere(radius=1.0, theta_resolution=60, phi_resolution=60)
    pl.add_mesh(sphere, color="white", lighting=False)
    pl.camera_position = CAMERA
    covered = pl.screenshot()[..., 0] > 0
    pl.close()
    grown = covered.copy()  # two pixels round the silhouette: its antialiased edge
    for axis in (0, 1):
        for shift in (-2, -1, 1, 2):
            grown |= np.roll(covered, shift, axis=axis)
    return ~grown


@pytest.mark.parametrize("name", list(PASSES))
@pytest.mark.parametrize(
    "reflection", [True, {"method": "spheremap"}, {"reflectivity": 0.5}], ids=str
)
def test_a_render_pass_sees_the_mirror_as_it_sees_any_surface(name, reflection):
    plain, _ = _frames(PASSES[name], False)
    mirror, still = _frames(PASSES[name], reflection)
    outside = _outside_the_mirror()
    changed = np.abs(mirror - plain).max(axis=2) > 8
    # before: the shadow's penumbra lost (a light's shadow of the mirror wrong, 358 px),
    # SSAO's occlusion round the mirror (1,230 px)
    assert changed[outside].sum() == 0, f"{changed[outside].sum()} px outside the mirror changed"
    np.testing.assert_array_equal(still, mirror)  # before: SSAO read unset normals (870 px)
    inside = ~outside
    assert np.abs(mirror - plain).max(axis=2)[inside].mean() > 10  # it does reflect

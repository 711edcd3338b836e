"""What shows behind the objects: a skybox in the mirror, overlays kept out of it."""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

import pvenvmap  # noqa: F401

COLOURS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (0, 255, 255), (255, 0, 255)]
DIRECTIONS = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
SIZE = 200


@pytest.fixture(scope="module")
def skybox_texture():
    faces = [pv.Texture(np.tile(np.array(c, np.uint8), (4, 4, 1))).to_image() for c in COLOURS]
    return pv.Texture(faces)


def _seen_directly(texture, direction):
    pl = pv.Plotter(off_screen=True, window_size=(64, 64))
    pl.add_actor(texture.to_skybox())
    up = (0, 0, 1) if direction[2] == 0 else (0, 1, 0)
    pl.camera_position = [(0, 0, 0), direction, up]
    colour = pl.screenshot()[32, 32].astype(int)
    pl.close()
    return colour


@pytest.mark.parametrize("method", ["auto", "spheremap", "cubemap", "localized"])
def test_a_skybox_shows_in_the_mirror_in_each_reflected_direction(skybox_texture, method):
    """A skybox has no bounds (``GetBounds()`` is None): it broke ``add_mesh``; it is
    drawn by the captures like any prop, at infinity."""
    expected = {d: _seen_directly(skybox_texture, d) for d in DIRECTIONS}
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    pl.add_actor(skybox_texture.to_skybox())
    pl.add_mesh(
        pv.Sphere(radius=1.0, theta_resolution=60, phi_resolution=60),
        dynamic_reflection={"method": method},
    )
    pl.camera_position = [(0, -6, 0), (0, 0, 0), (0, 0, 1)]
    pl.camera.view_angle = 30.0
    image = pl.screenshot().astype(int)
    pl.close()
    half = SIZE // 2
    # On screen the sphere's radius is about 0.33 * SIZE / 2 px: where its normal is n, a
    # ray from the camera reflects to r = d - 2 (d . n) n.
    radius_px = SIZE / 2 / np.tan(np.radians(15.0)) / np.sqrt(35.0)
    probes = {
        (0, -1, 0): (half, half),  # the centre reflects back at the camera
        (0, 0, 1): (half - int(0.8 * radius_px), half),  # near the top rim: up
        (0, 0, -1): (half + int(0.8 * radius_px), half),  # near the bottom rim: down
        (1, 0, 0): (half, half + int(0.8 * radius_px)),  # right rim: +x
        (-1, 0, 0): (half, half - int(0.8 * radius_px)),  # left rim: -x
    }
    for direction, (row, column) in probes.items():
        got = image[row, column]
        assert np.abs(got - expected[direction]).max() < 40, (direction, got, expected[direction])


@pytest.mark.parametrize("method", ["spheremap", "cubemap", "localized"])
def test_a_skybox_makes_no_map_again_while_nothing_changes(method):
    """VTK's skybox marks its own mapper modified when it first draws (it makes its shader
    then): keyed on the mapper, every map made on a skybox's first frame was made again on
    the second still frame ([1, 2, 2, 2] captures).  A new texture still remakes the map."""

    def solid(colours):
        faces = [pv.Texture(np.tile(np.array(c, np.uint8), (4, 4, 1))).to_image() for c in colours]
        return pv.Texture(faces)

    first, grey = solid(COLOURS), solid([(128, 128, 128)] * 6)
    pl = pv.Plotter(off_screen=True, window_size=(96, 96))
    pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
    sky = first.to_skybox()
    pl.add_actor(sky)
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": method})
    reflection = pl.reflections[actor]
    try:
        captures = []
        for _ in range(4):
            pl.render()
            pl.screenshot()
            captures.append(reflection.captures)
        assert captures == [1, 1, 1, 1]
        sky.SetTexture(grey)
        pl.render()
        assert reflection.captures == 2
    finally:
        first.ReleaseGraphicsResources(pl.render_window)  # no longer the skybox's
        pl.close()


def test_overlays_and_props_without_bounds_never_break_a_capture_or_show_in_it(skybox_texture):
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    pl.background_color = "white"
    pl.add_actor(skybox_texture.to_skybox())
    pl.add_text("TEXT", font_size=40, color="black")
    pl.add_axes()
    cube = pv.Cube(center=(3, 0, 0))
    cube.cell_data["values"] = np.arange(6.0)
    pl.add_mesh(cube, scalars="values", cmap="autumn", lighting=False, show_scalar_bar=True)
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": "cubemap", "resolution": 64})
    pl.screenshot()
    atlas = pl.reflections[actor].images()["atlas"].astype(int)
    pl.close()
    # the text is black and the sky has no black: none of it in the faces
    assert np.count_nonzero(atlas.max(axis=2) < 30) == 0


@pytest.mark.parametrize("method", ["auto", "spheremap", "cubemap", "localized"])
def test_a_gradient_background_is_a_sky_dome_in_the_mirror(method):
    """PyVista's gradient is drawn in screen space; in the mirror it is a dome in the camera's
    frame: the top colour straight up, the bottom straight down, their mean on the horizon.
    Before, a capture's background was the bottom colour alone (black)."""
    bottom, top = np.array([0.0, 0.0, 0.0]), np.array([135, 206, 235]) / 255.0
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    pl.set_background("black", top="skyblue")
    mirror = pv.Sphere(radius=1.0, theta_resolution=60, phi_resolution=60)
    pl.add_mesh(mirror, dynamic_reflection={"method": method})
    pl.camera_position = [(0, -6, 0), (0, 0, 0), (0, 0, 1)]
    pl.camera.view_angle = 30.0
    image = pl.screenshot().astype(float) / 255.0
    pl.close()
    half = SIZE // 2
    radius_px = SIZE / 2 / np.tan(np.radians(15.0)) / np.sqrt(35.0)
    offset = int(0.8 * radius_px)
    # reflected directions there: (0, -1, 0), and about 0.96 up or down
    for (row, column), weight in (
        ((half, half), 0.5),
        ((half - offset, half), 0.98),
        ((half + offset, half), 0.02),
    ):
        expected = bottom + weight * (top - bottom)
        got = image[row, column]
        assert np.abs(got - expected).max() < 0.08, ((row, column), got, expected)

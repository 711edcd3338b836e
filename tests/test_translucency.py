"""Translucent mirrors and translucent actors beside a mirror.

Captures draw translucent actors as the main view does: blended, depth-tested
against the opaque ones, with no GL error (Mesa's own reports fail a test:
conftest.py), and a translucent mirror leaves the rest of the frame and its
change key alone.
"""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

import pvenvmap  # noqa: F401
from pvenvmap.methods import ENVIRONMENT_METHODS

SIZE = 200


def _floor_scene(*, method, hidden_cube, depth_peeling=False):
    # VTK 9.7's depth peeling copies the opaque depth out of a multisampled window
    # through a 24-bit buffer, a GL error of VTK's own (pvenvmap or not) where the
    # window's depth is 32-bit: peeled scenes here are not multisampled.
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    if depth_peeling:
        pl.ren_win.SetMultiSamples(0)
        pl.enable_depth_peeling()
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red", opacity=0.5)
    pl.add_mesh(pv.Plane(center=(0, 0, -1.2), i_size=6, j_size=6), color="gray")
    if hidden_cube:
        # translucent, and under the opaque floor: neither the main view nor a capture
        # from the sphere's centre may show it
        box = pv.Cube(center=(0, 0, -2.2), x_length=1.5, y_length=1.5, z_length=0.5)
        pl.add_mesh(box, color="white", opacity=0.5)
    pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": method, "resolution": 64})
    pl.camera_position = [(0, -5, 0.3), (0, 0, 0), (0, 0, 1)]
    return pl


def _shot(pl):
    image = pl.screenshot().astype(int)  # the first frame
    pl.render()  # a second: the first capture's state must not leak into it
    image = pl.screenshot().astype(int)
    pl.close()
    return image


@pytest.mark.parametrize("method", ENVIRONMENT_METHODS)
def test_a_translucent_actor_hidden_under_an_opaque_floor_stays_hidden_in_the_mirror(method):
    """The capture depth-tests translucent actors against opaque ones (it blitted the
    depth between buffers of different formats, a GL error, and drew them through)."""
    hidden = _shot(_floor_scene(method=method, hidden_cube=True))
    absent = _shot(_floor_scene(method=method, hidden_cube=False))
    changed = np.abs(hidden - absent).max(axis=2) > 8
    assert np.count_nonzero(changed) == 0, f"{np.count_nonzero(changed)} pixels show the cube"


def _atlas(pl):
    pl.show(auto_close=False)
    pl.render()
    atlas = pl.reflections[pl.actors[list(pl.actors)[-1]]].images()["atlas"].astype(int)
    pl.close()
    return atlas


@pytest.mark.parametrize("method", ["spheremap", "cubemap", "localized"])
def test_with_depth_peeling_the_capture_still_hides_what_the_floor_hides(method):
    """The faces themselves, read from the atlas: VTK's own screenshot of a depth-peeled
    frame with translucent actors raises a GL error of its own, with or without pvenvmap."""
    hidden = _atlas(_floor_scene(method=method, hidden_cube=True, depth_peeling=True))
    absent = _atlas(_floor_scene(method=method, hidden_cube=False, depth_peeling=True))
    changed = np.abs(hidden - absent).max(axis=2) > 8
    assert np.count_nonzero(changed) == 0, f"{np.count_nonzero(changed)} atlas texels show it"


def test_a_translucent_actor_in_view_of_the_mirror_is_reflected_blended():
    """The red translucent cube shows in the mirror, mixed with what is behind it."""
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    pl.background_color = "white"
    # behind the camera, which sees the mirror through nothing
    pl.add_mesh(
        pv.Cube(center=(0, -5, 0), x_length=6, z_length=6), color="red", opacity=0.5, lighting=False
    )
    pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": "cubemap", "resolution": 64})
    pl.camera_position = [(0, -3, 0), (0, 0, 0), (0, 0, 1)]
    image = pl.screenshot().astype(int)
    pl.close()
    centre = image[SIZE // 2 - 3 : SIZE // 2 + 3, SIZE // 2 - 3 : SIZE // 2 + 3].reshape(-1, 3)
    red, green, blue = centre.mean(axis=0)
    # what the mirror's centre reflects is the cube in front of the white sky: pinker
    # than red, redder than white
    assert red > 200 and 40 < green < 230 and 40 < blue < 230, (red, green, blue)


def _walls_scene(
    *, reflect, opacity=0.5, mirror_colour="white", background=None, walls=True, sphere=True
):
    """A red wall behind a mirror sphere, a green one behind the camera."""
    pl = pv.Plotter(off_screen=True, window_size=(400, 300))
    if walls:
        pl.add_mesh(
            pv.Plane(center=(0, 0, -4), direction=(0, 0, 1), i_size=20, j_size=20), color="red"
        )
        pl.add_mesh(
            pv.Plane(center=(0, 0, 8), direction=(0, 0, -1), i_size=20, j_size=20), color="green"
        )
    if background is not None:
        pl.background_color = background
    if sphere:
        pl.add_mesh(
            pv.Sphere(radius=1.0),
            color=mirror_colour,
            opacity=opacity,
            lighting=bool(walls),
            dynamic_reflection=reflect,
        )
    pl.camera_position = [(0, 0, 6), (0, 0, 0), (0, 1, 0)]
    return pl


def _outside_the_mirror():
    pl = _walls_scene(reflect=False, opacity=1.0, background="black", walls=False)
    mask = pl.screenshot()[..., :3].max(axis=2) > 0
    pl.close()
    for axis in (0, 1):  # the silhouette's edge is shaded, not the scene
        mask = mask | np.roll(mask, 1, axis) | np.roll(mask, -1, axis)
    return ~mask


@pytest.mark.parametrize("method", ["localized", "spheremap", "cubemap"])
def test_a_translucent_mirror_recapturing_leaves_the_rest_of_the_frame_alone(method):
    """Every frame recaptures (``update="always"``); outside the mirror each must be what
    the scene draws without reflections.  localized's layers rendered after the cameras
    were marked modified, and the walls were lit with the last layer's lights."""
    outside = _outside_the_mirror()
    plain = _walls_scene(reflect=False)
    mirror = _walls_scene(reflect={"method": method, "update": "always"})
    reflection = next(iter(mirror.reflections))
    expected, image = plain.screenshot().astype(int), mirror.screenshot().astype(int)
    for frame in range(3):
        changed = (np.abs(image - expected).max(axis=2) > 8) & outside
        assert np.count_nonzero(changed) == 0, (
            f"frame {frame}: {np.count_nonzero(changed)} of {np.count_nonzero(outside)} "
            "pixels outside the mirror differ"
        )
        plain.render()
        mirror.render()
        expected, image = plain.screenshot().astype(int), mirror.screenshot().astype(int)
    assert reflection.captures == 4
    plain.close()
    mirror.close()


@pytest.mark.parametrize("method", ["localized", "spheremap", "planar"])
def test_a_translucent_prop_does_not_recapture_a_still_scene(method):
    """VTK's translucent pass touches every prop's MTime once (``SetPropertyKeys``) when
    translucent geometry first joins a frame: that changes nothing a capture shows."""
    pl = _walls_scene(reflect=False, sphere=False)
    if method == "planar":
        mirror = pl.add_mesh(
            pv.Plane(center=(0, -1.5, 0), direction=(0, 1, 0), i_size=3, j_size=3),
            opacity=0.5,
            dynamic_reflection={"method": method},
        )
    else:
        pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="blue", opacity=0.5)
        mirror = pl.add_mesh(pv.Sphere(), opacity=0.5, dynamic_reflection={"method": method})
    reflection = pl.reflections[mirror]
    pl.show(auto_close=False)
    counts = [reflection.captures]
    for _ in range(5):
        pl.render()
        counts.append(reflection.captures)
    pl.close()
    assert counts == [1] * 6, counts

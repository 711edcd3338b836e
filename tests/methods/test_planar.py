"""A flat mirror shows what a mirror shows: the scene's mirror image, rendered directly."""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

from pvenvmap.tools import regimes

SIZE = regimes.PLANAR_WINDOW
CAMERA = regimes.PLANAR_CAMERA


MIRRORS = {
    "floor": (lambda: pv.Plane(i_size=9, j_size=9), np.eye(4)),
    "tilted-disc-with-hole": (
        lambda: pv.Disc(inner=1.2, outer=4.5, c_res=96),
        pv.core.utilities.transformations.axis_angle_rotation((1, 1, 0), 25.0)
        @ np.array([[1, 0, 0, 0.3], [0, 1, 0, -0.2], [0, 0, 1, -0.4], [0, 0, 0, 1.0]]),
    ),
}


@pytest.mark.parametrize("name", list(MIRRORS))
def test_planar_mirror_matches_the_mirror_image_rendered_directly(name):
    make_mesh, matrix = MIRRORS[name]
    error = regimes.planar_mirror_error(make_mesh(), matrix)
    assert error["method"] == "planar" and error["pixels"] > 3000
    assert error["truth_contrast"] > 0.1  # the objects are in the mirror, not only sky
    # measured: floor 36.8 dB / 1.0%, tilted disc 40.9 dB / 0.4%
    assert error["psnr"] >= 35.0 and error["wrong_fraction"] <= 0.03, error


@pytest.mark.parametrize("name", list(MIRRORS))
def test_a_parallel_projection_gets_the_same_exact_mirror(name):
    make_mesh, matrix = MIRRORS[name]
    error = regimes.planar_mirror_error(make_mesh(), matrix, parallel=True)
    assert error["truth_contrast"] > 0.1 and error["pixels"] > 3000
    # measured: floor 36.9 dB / 1.1%, tilted disc 41.1 dB / 0.4%
    assert error["psnr"] >= 35.0 and error["wrong_fraction"] <= 0.03, error


def test_an_environment_map_on_a_floor_shows_nothing_of_what_stands_on_it():
    """The reason a flat mirror needs its own method (measured 11.1 dB, 29% wrong)."""
    make_mesh, matrix = MIRRORS["floor"]
    error = regimes.planar_mirror_error(make_mesh(), matrix, method="spheremap")
    assert error["psnr"] < 15.0 and error["wrong_fraction"] > 0.2, error


def test_auto_draws_a_floor_with_the_planar_mirror():
    make_mesh, matrix = MIRRORS["floor"]
    error = regimes.planar_mirror_error(make_mesh(), matrix, method="auto")
    assert error["method"] == "planar" and error["psnr"] >= 35.0


def test_seen_from_behind_the_mirror_reflects_what_is_on_that_side(make_plotter):
    """VTK draws both sides of a surface, so the mirror reflects on the camera's side: a
    cube below the floor seen from below is the cube above seen from above, mirrored."""

    def shot(*, below, reflect):
        sign = -1.0 if below else 1.0
        pl = make_plotter(window_size=SIZE)
        pl.background_color = "white"
        pl.add_mesh(pv.Cube(center=(0, 0, 1.5 * sign)), color="red", lighting=False)
        options = {"method": "planar"} if reflect else False
        pl.add_mesh(pv.Plane(i_size=6, j_size=6), color="tan", dynamic_reflection=options)
        pl.camera_position = [(3.0, -4.0, 3.0 * sign), (0, 0, 0), (0, 0, sign)]
        pl.reset_camera_clipping_range()
        pl.render()
        return pl.screenshot().astype(int)

    def red(image):
        return int(np.count_nonzero((image[..., 0] > 150) & (image[..., 1] < 80)))

    above, from_below = shot(below=False, reflect=True), shot(below=True, reflect=True)
    plain_below = shot(below=True, reflect=False)
    assert red(from_below) > red(plain_below) + 200, "no reflection of the cube below"
    differ = np.abs(from_below - above[:, ::-1]).max(axis=2) > 40
    assert differ.mean() < 0.02, f"{differ.mean():.1%} of the pixels differ"


def test_planar_refuses_a_curved_mesh_and_names_the_way_out(make_plotter):
    pl = make_plotter()
    with pytest.raises(ValueError, match=r"needs a flat reflector.*method='auto'"):
        pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": "planar"})
    assert len(pl.renderer.actors) == 0


def test_a_moving_camera_recaptures_and_a_still_one_does_not(make_plotter, frame):
    pl = make_plotter()
    pl.add_mesh(pv.Cube(center=(0, 0, 1.5)), color="red")
    actor = pl.add_mesh(pv.Plane(i_size=6, j_size=6), dynamic_reflection={"method": "planar"})
    pl.camera_position = CAMERA
    frame(pl)
    reflection = pl.reflections[actor]
    captures = reflection.captures
    assert captures == 1
    frame(pl)
    assert reflection.captures == captures
    pl.camera.position = (5.0, -7.5, 4.0)  # a translation alone changes a planar mirror
    frame(pl)
    assert reflection.captures == captures + 1
    assert "mirror_view" in reflection.images()

"""The distance-corrected cube map against the true mirror (the ray-traced truth)."""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

from pvenvmap.tools import regimes


@pytest.mark.parametrize(
    ("scene", "psnr", "wrong", "gain"),
    [
        # measured at 128-px faces in a 160-px window: cubemap / localized
        ("far", 29.5, 0.01, 8.5),  # 21.0 dB, 2.4% / 30.7 dB, 0.56%
        # near: 18.5 dB, 7.4% before the background and shell layers
        ("near", 23.5, 0.02, 8.5),  # 14.9 dB, 9.8% / 24.3 dB, 1.3%
        # concave: 14.6 dB, 7.9% before the rim bisection
        ("concave", 18.0, 0.045, 15.0),  # 3.0 dB, 84% / 19.2 dB, 2.8%
    ],
)
def test_localized_follows_each_ray_from_the_surface(scene, psnr, wrong, gain):
    plain = regimes.true_mirror_error(scene, "cubemap")
    localized = regimes.true_mirror_error(scene, "localized")
    assert localized["psnr"] >= psnr and localized["wrong_fraction"] <= wrong, localized
    assert localized["psnr"] >= plain["psnr"] + gain, (plain, localized)


def test_with_nothing_to_hit_the_lookup_falls_back_to_the_map_never_to_black(make_plotter):
    pl = make_plotter(window_size=(120, 120))
    pl.background_color = (0.2, 0.4, 0.6)
    # environment="scene": the background itself, not the studio an empty scene gets
    pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": "localized", "environment": "scene"})
    pl.camera_position = [(0, -3, 0), (0, 0, 0), (0, 0, 1)]
    image = pl.screenshot()
    np.testing.assert_allclose(
        image[50:70, 50:70].reshape(-1, 3).mean(axis=0), [51, 102, 153], atol=3
    )


def test_turning_the_camera_does_not_recapture(make_plotter, frame):
    pl = make_plotter(lighting="none")  # lights that follow the camera would change the scene
    pl.add_mesh(pv.Cube(center=(1.5, 0, 0)), color="red", lighting=False)
    options = {"method": "localized", "resolution": 64}  # "auto" follows the zoom
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection=options)
    frame(pl)
    reflection = pl.reflections[actor]
    assert not reflection.view_dependent and reflection.captures == 1
    pl.camera.azimuth = 40
    frame(pl)
    assert reflection.captures == 1
    assert set(reflection.images()) >= {"atlas", "distance"}


def test_only_objects_near_the_mirror_make_the_layers_behind_them(make_plotter, frame):
    """What a near object hides is captured (its far side, what lies behind); far scenes pay
    nothing for it."""
    pl = make_plotter(lighting="none")
    far_cube = pv.Cube(center=(8, 0, 0), x_length=4, y_length=4, z_length=4)
    pl.add_mesh(far_cube, color="red", lighting=False)
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": "localized", "resolution": 64})
    frame(pl)
    reflection = pl.reflections[actor]
    assert "background" not in reflection.images()
    pl.add_mesh(pv.Plane(center=(0, 0, -1.1), i_size=4, j_size=4), color="gray", lighting=False)
    frame(pl)
    background = reflection.images()["background"]
    assert background.shape == (2 * 16, 3 * 16, 3)  # a quarter of the faces' edge
    # The floor is left out of it: the red cube still shows, and nothing grey does.
    grey = np.all(np.abs(background.astype(int) - 128) < 8, axis=-1)
    red = (background[..., 0] > 200) & (background[..., 1] < 60)
    assert red.any() and not grey.any()


def test_a_body_closed_around_its_centre_gets_no_layer_of_itself(make_plotter, frame):
    """From inside a closed body the self layer would hold only the inside of its walls, and
    rays from the outside would meet it falsely (speckles): a bowl gets the layer, a closed
    peanut whose centre is inside it does not."""
    grid = pv.ImageData(dimensions=(40, 30, 30), spacing=(0.1, 0.1, 0.1), origin=(-2, -1.5, -1.5))
    x, y, z = grid.points.T
    # two blobs joined by a thin neck, through which the centre passes
    grid["f"] = sum(np.exp(-((x - c) ** 2 + y**2 + z**2) / 0.35) for c in (-0.8, 0.8))
    peanut = grid.contour([0.3], scalars="f")
    bowl = pv.Sphere(radius=1.5, start_phi=70, end_phi=180).rotate_x(80)
    layers = {}
    for name, mesh in (("peanut", peanut), ("bowl", bowl)):
        pl = make_plotter(lighting="none")
        pl.add_mesh(pv.Cube(center=(6, 0, 0)), color="red", lighting=False)
        options = {"method": "localized", "resolution": 64}
        actor = pl.add_mesh(mesh, dynamic_reflection=options)
        image = frame(pl)
        reflection = pl.reflections[actor]
        assert reflection.checks.concave, name  # both see themselves by the shape check
        layers[name] = "self_normals" in reflection.images()
        assert image.std() > 5
    assert layers == {"peanut": False, "bowl": True}


@pytest.mark.parametrize(
    ("scene", "psnr", "wrong"),
    [
        # the targets against the true mirror at 256-px faces; measured in the 256-px window:
        ("far", 30.0, 0.005),  # 32.78 dB, 0.38%
        ("near", 25.0, 0.03),  # 26.51 dB, 0.90%
        ("concave", 15.0, 0.30),  # 18.67 dB, 2.83%
    ],
)
def test_the_true_mirror_targets_at_256_px(scene, psnr, wrong):
    error = regimes.true_mirror_error(scene, "localized", resolution=256, window=256)
    assert error["psnr"] >= psnr and error["wrong_fraction"] <= wrong, error

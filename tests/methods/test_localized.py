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
        ("far", 27.0, 0.02, 6.0),  # 21.0 dB, 2.4% / 29.6 dB, 1.1%
        ("near", 17.5, 0.085, 2.5),  # 14.9 dB, 9.8% / 18.5 dB, 7.4%
        ("concave", 13.5, 0.12, 9.0),  # 3.0 dB, 84% / 14.6 dB, 7.8%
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
    pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": "localized"})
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

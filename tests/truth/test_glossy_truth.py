"""The glossy truth: its estimator against the split sum, and renders against it."""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

import pvenvmap  # noqa: F401
from pvenvmap.geometry import ggx
from pvenvmap.tools import measure, scenes
from pvenvmap.truth import glossy


def _albedo_by_quadrature(roughness, n_dot_v, steps=600):
    """A white metal's directional albedo, the BRDF integrated over a fine grid of the
    hemisphere (D G / (4 (n.l)(n.v)) (n.l) d omega): independent of the sampling."""
    a2 = float(ggx.alpha(roughness)) ** 2
    theta = (np.arange(steps) + 0.5) / steps * (np.pi / 2)
    phi = (np.arange(2 * steps) + 0.5) / (2 * steps) * 2 * np.pi
    t, p = np.meshgrid(theta, phi, indexing="ij")
    light = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], axis=-1)
    view = np.array([np.sqrt(1 - n_dot_v**2), 0.0, n_dot_v])
    half = light + view
    half /= np.linalg.norm(half, axis=-1, keepdims=True)
    n_dot_l, n_dot_h = light[..., 2], half[..., 2]
    d = a2 / (np.pi * (n_dot_h**2 * (a2 - 1) + 1) ** 2)
    lam_v = n_dot_l * np.sqrt(a2 + n_dot_v**2 * (1 - a2))
    lam_l = n_dot_v * np.sqrt(a2 + n_dot_l**2 * (1 - a2))
    g = 2 * n_dot_l * n_dot_v / (lam_v + lam_l)
    brdf = d * g / (4 * n_dot_l * n_dot_v)
    d_omega = np.sin(t) * (np.pi / 2 / steps) * (2 * np.pi / (2 * steps))
    return float(np.sum(brdf * n_dot_l * d_omega))


@pytest.mark.parametrize("roughness", [0.3, 0.5, 0.8])
@pytest.mark.parametrize("n_dot_v", [1.0, 0.5, 0.2])
def test_a_white_furnace_gives_the_albedo_the_brdf_integrates_to(roughness, n_dot_v):
    """In a uniform white environment a white metal (F0 = 1) reflects its directional
    albedo: the Monte Carlo estimator against a quadrature of the same BRDF."""
    incoming = np.array([[-np.sqrt(1 - n_dot_v**2), 0.0, -n_dot_v]])
    normal = np.array([[0.0, 0.0, 1.0]])
    rays, weights, v_dot_h = glossy.sample_rays(incoming, normal, roughness, count=8192)
    white = np.ones((len(rays), 3))
    albedo = glossy.combine(white, weights, v_dot_h, np.ones(3), 8192)[0, 0] ** 2.2
    assert albedo == pytest.approx(_albedo_by_quadrature(roughness, n_dot_v), abs=0.02)
    assert np.all(rays[weights > 0] @ normal[0] > 0)


def test_at_normal_incidence_the_truths_horizon_is_the_lobes():
    """The Monte Carlo lobe about the normal and the split sum's about the mirror direction
    are the same at normal incidence: a horizon through the mirror direction is half lit."""
    incoming = np.array([[0.0, 0.0, -1.0]])
    rays, weights, v_dot_h = glossy.sample_rays(incoming, np.array([[0.0, 0.0, 1.0]]), 0.4, 4096)
    sky = (rays[:, 1] > 0.0).astype(float)[:, None] * np.ones(3)
    lit = glossy.combine(sky, weights, v_dot_h, np.ones(3), 4096)[0, 0] ** 2.2
    total = glossy.combine(np.ones_like(sky), weights, v_dot_h, np.ones(3), 4096)[0, 0] ** 2.2
    assert lit / total == pytest.approx(float(ggx.horizon_blur([0.0], 0.4)[0]), abs=0.02)


def _rough_room(pl, roughness):
    scenes.add_room(pl, half_size=6.0)
    actor = pl.add_mesh(
        pv.Sphere(radius=1.0, theta_resolution=96, phi_resolution=96),
        pbr=True,
        metallic=1.0,
        roughness=roughness,
        color="white",
        dynamic_reflection={"method": "cubemap", "resolution": 128},
    )
    pl.camera_position = [(0.5, -4.0, 1.2), (0, 0, 0), (0, 0, 1)]
    return actor


def _psnr(image, truth):
    mask = measure.reflector_pixels(truth)
    mse = np.mean((image[mask] - truth.image[mask]) ** 2)
    return -10.0 * np.log10(max(mse, 1e-12))


def test_a_rough_reflector_matches_the_glossy_truth_a_mirror_would_miss():
    pl = pv.Plotter(off_screen=True, window_size=(128, 128), lighting="none")
    actor = _rough_room(pl, 0.35)
    rough = pl.screenshot() / 255.0
    _, truth = measure.error_against_truth(rough, pl, mode="surface")
    actor.prop.roughness = 0.0  # the same scene drawn as a sharp mirror
    pl.render()
    sharp = pl.screenshot() / 255.0
    pl.close()
    rough_db, sharp_db = _psnr(rough, truth), _psnr(sharp, truth)
    print(f"against the glossy truth: rough {rough_db:.1f} dB, sharp {sharp_db:.1f} dB")
    # 18.3 and 12.3 dB: the split sum's lobe about the mirror direction, and its fitted
    # scale and bias, against the true view-dependent lobe (docs/materials.md)
    assert rough_db > 17.0
    assert rough_db > sharp_db + 4.0

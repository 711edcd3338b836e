"""The glossy truth: Monte Carlo GGX reflection about the surface normal (pure numpy).

Where a reflector of the truth (:mod:`pvenvmap.truth.reference`) has a PBR material, each
pixel averages ``count`` rays drawn from the GGX distribution of half-vectors about its
normal (Hammersley points, rotated per pixel so that the error is noise, not banding),
each weighted by Fresnel (Schlick, ``F0`` from metallic and the base colour) and the
height-correlated Smith masking, in linear colour:
``L_o = mean(F(v.h) G(l, v) (v.h) / ((n.h)(n.v)) L(l))``, the estimator of importance
sampling ``D (n.h)``.  No split-sum approximation: the shaders' (:mod:`pvenvmap.geometry.ggx`)
is what it measures.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..geometry import ggx

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

SAMPLES = 48
"""Rays per reflector pixel of a rough material."""


def _frames(normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    helper = np.where(np.abs(normals[:, 2:3]) < 0.999, [[0.0, 0.0, 1.0]], [[1.0, 0.0, 0.0]])
    tangent = np.cross(helper, normals)
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    return tangent, np.cross(normals, tangent)


def sample_rays(
    incoming: ArrayLike, normals: ArrayLike, roughness: float, count: int = SAMPLES, seed: int = 0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Reflected rays of a GGX surface and their weights.

    Parameters
    ----------
    incoming : (n, 3) float
        Unit directions of the rays that hit the surface.
    normals : (n, 3) float
        Unit normals there, towards the incoming ray's side.
    roughness : float
        VTK's roughness (``alpha = roughness ** 2``).
    count : int
    seed : int

    Returns
    -------
    directions : (n * count, 3) float
        The rays, ``count`` per pixel in a row.
    weights : (n * count,) float
        ``G (v.h) / ((n.h)(n.v))``: zero below the surface.
    v_dot_h : (n * count,) float
        For Fresnel.
    """
    d = np.asarray(incoming, dtype=float)
    n = np.asarray(normals, dtype=float)
    shift = np.random.default_rng(seed).random((len(d), 1, 2))
    uv = (ggx.hammersley(count)[None] + shift) % 1.0
    local = ggx.sample_half_vectors(uv.reshape(-1, 2), roughness).reshape(len(d), count, 3)
    tangent, bitangent = _frames(n)
    h = (
        local[..., 0:1] * tangent[:, None]
        + local[..., 1:2] * bitangent[:, None]
        + local[..., 2:3] * n[:, None]
    )
    v = -d[:, None]
    v_dot_h = np.sum(v * h, axis=2)
    directions = 2.0 * v_dot_h[..., None] * h - v
    n_dot_l = np.sum(directions * n[:, None], axis=2)
    n_dot_v = np.clip(np.sum(v[:, 0] * n, axis=1), 1e-6, 1.0)[:, None]
    n_dot_h = np.clip(local[..., 2], 1e-6, 1.0)
    a2 = float(ggx.alpha(roughness)) ** 2
    lam_v = n_dot_l * np.sqrt(a2 + n_dot_v * n_dot_v * (1.0 - a2))
    lam_l = n_dot_v * np.sqrt(a2 + n_dot_l * n_dot_l * (1.0 - a2))
    masking = 2.0 * n_dot_l * n_dot_v / np.maximum(lam_v + lam_l, 1e-12)  # Smith G2
    weights = np.where(
        n_dot_l > 0.0, masking * np.clip(v_dot_h, 0.0, 1.0) / (n_dot_h * n_dot_v), 0.0
    )
    return directions.reshape(-1, 3), weights.ravel(), np.clip(v_dot_h, 0.0, 1.0).ravel()


def fresnel(f0: ArrayLike, cos_theta: ArrayLike) -> np.ndarray:
    """(n, 3) float: Schlick's Fresnel for linear ``f0`` (3,) at each ``cos_theta`` (n,)."""
    c = np.asarray(cos_theta, dtype=float)[:, None]
    f0 = np.asarray(f0, dtype=float)[None]
    return f0 + (1.0 - f0) * (1.0 - c) ** 5


def combine(
    colours: ArrayLike, weights: ArrayLike, v_dot_h: ArrayLike, f0: ArrayLike, count: int
) -> np.ndarray:
    """(n, 3) float: the pixels' display colours from their ``count`` rays' colours."""
    linear = np.asarray(colours, dtype=float) ** 2.2
    terms = linear * fresnel(f0, v_dot_h) * np.asarray(weights)[:, None]
    mean = terms.reshape(-1, count, 3).mean(axis=1)
    return np.clip(mean, 0.0, None) ** (1.0 / 2.2)

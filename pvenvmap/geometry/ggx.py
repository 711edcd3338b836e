"""The GGX microfacet model VTK's PBR uses, for glossy reflections (pure numpy).

VTK's PBR material (``pbr=True``) has a roughness ``r``; the GGX distribution's width is
``alpha = r ** 2``.  A glossy reflection is the environment convolved with the GGX lobe
about the mirror direction (the split-sum approximation: view, normal and mirror
direction taken as one), weighted by Fresnel (Schlick, ``F0`` from metallic and the base
colour).  The shaders (:mod:`pvenvmap.render.glossy`, :mod:`pvenvmap.render.material`)
implement these same formulas; the functions here are their reference and the tests'.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

DIELECTRIC_F0 = 0.04
"""Normal-incidence reflectance of a dielectric (VTK's ``baseF0`` default)."""

MIN_HIGHLIGHT_ROUGHNESS = 0.08
"""A light's highlight is drawn at least this rough: a perfect mirror reflects a point
light in a single point, which no pixel shows (a chrome ball under a light shows one)."""


def alpha(roughness: ArrayLike) -> np.ndarray:
    """GGX width ``alpha = roughness ** 2`` (VTK's and Disney's mapping)."""
    return np.asarray(roughness, dtype=float) ** 2


def distribution(cos_theta_h: ArrayLike, roughness: float) -> np.ndarray:
    """The GGX normal distribution ``D`` at the angle between normal and half-vector.

    Examples
    --------
    >>> from pvenvmap.geometry.ggx import distribution
    >>> bool(distribution(1.0, 0.5) > distribution(0.9, 0.5))
    True
    """
    a2 = float(alpha(roughness)) ** 2
    c = np.asarray(cos_theta_h, dtype=float)
    return a2 / (np.pi * (c * c * (a2 - 1.0) + 1.0) ** 2)


def hammersley(count: int) -> np.ndarray:
    """(count, 2) float: the Hammersley points in the unit square (the shaders' pattern)."""
    i = np.arange(count, dtype=np.uint32)
    bits = i.copy()
    bits = ((bits << 16) | (bits >> 16)) & 0xFFFFFFFF
    bits = ((bits & 0x55555555) << 1) | ((bits & 0xAAAAAAAA) >> 1)
    bits = ((bits & 0x33333333) << 2) | ((bits & 0xCCCCCCCC) >> 2)
    bits = ((bits & 0x0F0F0F0F) << 4) | ((bits & 0xF0F0F0F0) >> 4)
    bits = ((bits & 0x00FF00FF) << 8) | ((bits & 0xFF00FF00) >> 8)
    return np.stack([(i + 0.5) / count, bits.astype(float) / 2.0**32], axis=1)


def sample_half_vectors(uv: ArrayLike, roughness: float) -> np.ndarray:
    """(n, 3) float: half-vectors about +z distributed as ``D cos(theta_h)`` (importance
    sampling of GGX) for points ``uv`` (n, 2) of the unit square."""
    uv = np.asarray(uv, dtype=float)
    a = float(alpha(roughness))
    phi = 2.0 * np.pi * uv[:, 0]
    cos_t = np.sqrt((1.0 - uv[:, 1]) / (1.0 + (a * a - 1.0) * uv[:, 1]))
    sin_t = np.sqrt(np.clip(1.0 - cos_t**2, 0.0, 1.0))
    return np.stack([sin_t * np.cos(phi), sin_t * np.sin(phi), cos_t], axis=1)


def lobe_directions(roughness: float, count: int = 4096) -> tuple[np.ndarray, np.ndarray]:
    """The split-sum lobe about +z: light directions and their weights (``dot(n, l)``).

    Returns
    -------
    directions : (m, 3) float
        Unit directions with ``z > 0``.
    weights : (m,) float
        Summing to 1.
    """
    h = sample_half_vectors(hammersley(count), roughness)
    # V = N = +z: L = 2 (V . H) H - V
    directions = 2.0 * h[:, 2:3] * h - np.array([0.0, 0.0, 1.0])
    keep = directions[:, 2] > 0.0
    weights = directions[keep, 2]
    return directions[keep], weights / weights.sum()


def horizon_blur(elevations: ArrayLike, roughness: float, count: int = 4096) -> np.ndarray:
    """The glossy reflection of a sharp horizon (1 above, 0 below) about a mirror direction
    at each elevation (radians): the prediction a rendered blur is checked against.

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.ggx import horizon_blur
    >>> horizon_blur([-1.0, 0.0, 1.0], 0.3).round(2)
    array([0. , 0.5, 1. ])
    """
    directions, weights = lobe_directions(roughness, count)
    out = []
    for elevation in np.asarray(elevations, dtype=float).ravel():
        # the lobe's axis turned up by ``elevation`` about x: its z becomes the elevation
        c, s = np.cos(elevation), np.sin(elevation)
        up = directions[:, 1] * c + directions[:, 2] * s
        out.append(float(weights[up > 0.0].sum()))
    return np.array(out)


def schlick(cos_theta: ArrayLike, f0: ArrayLike, roughness: float = 0.0) -> np.ndarray:
    """Schlick's Fresnel with Lagarde's roughness term (the reflection's weight at the
    viewing angle): ``F0 + (max(1 - r, F0) - F0) (1 - cos)^5``.

    Examples
    --------
    >>> from pvenvmap.geometry.ggx import schlick
    >>> float(schlick(1.0, 0.04)), float(schlick(0.0, 0.04))
    (0.04, 1.0)
    """
    c = np.clip(np.asarray(cos_theta, dtype=float), 0.0, 1.0)
    f0 = np.asarray(f0, dtype=float)
    return f0 + (np.maximum(1.0 - roughness, f0) - f0) * (1.0 - c) ** 5


def base_f0(base_colour: ArrayLike, metallic: float) -> np.ndarray:
    """(3,) float: normal-incidence reflectance, ``mix(0.04, base, metallic)`` as VTK's."""
    return DIELECTRIC_F0 + (np.asarray(base_colour, float) - DIELECTRIC_F0) * float(metallic)


def face_size_for(roughness: float, *, largest: int = 512, smallest: int = 16) -> int:
    """The cube-face edge a glossy map needs: about twelve texels across the lobe's width
    (the nearest power of two), ``largest`` for a mirror.

    Examples
    --------
    >>> from pvenvmap.geometry.ggx import face_size_for
    >>> face_size_for(0.0), face_size_for(0.2), face_size_for(0.5), face_size_for(1.0)
    (512, 128, 32, 16)
    """
    a = float(alpha(roughness))
    if a <= 0.0:
        return largest
    width = 2.0 * np.arctan(1.5 * a)  # the lobe's angular width (about its 80% mass)
    size = (np.pi / 2.0) / (width / 12.0)
    power = 2 ** int(np.round(np.log2(max(size, 1.0))))
    return int(np.clip(power, smallest, largest))


def env_brdf(roughness: float, n_dot_v: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """The split-sum's scale and bias (Karis' analytic fit, as the shader uses it).

    Examples
    --------
    >>> from pvenvmap.geometry.ggx import env_brdf
    >>> scale, bias = env_brdf(0.0, 1.0)
    >>> round(float(scale + bias), 2)
    1.0
    """
    c0 = np.array([-1.0, -0.0275, -0.572, 0.022])
    c1 = np.array([1.0, 0.0425, 1.04, -0.04])
    q = float(roughness) * c0 + c1
    n_dot_v = np.asarray(n_dot_v, dtype=float)
    a004 = np.minimum(q[0] * q[0], np.exp2(-9.28 * n_dot_v)) * q[0] + q[1]
    return a004 * -1.04 + q[2], a004 * 1.04 + q[3]


def environment_colour(
    env: ArrayLike,
    irradiance: ArrayLike,
    *,
    base: ArrayLike,
    metallic: float,
    roughness: float,
    n_dot_v: ArrayLike,
) -> np.ndarray:
    """A PBR surface's colour lit by its environment alone, as the shader computes it
    (VTK's multi-scatter split sum, in linear colour; ``env``, ``irradiance`` and the
    output display-encoded, ``base`` linear as VTK takes a property's colour).

    Parameters
    ----------
    env, irradiance : (n, 3) float
        The (glossy) map in the reflected direction and the irradiance about the normal.
    base : (3,) float
    metallic, roughness : float
    n_dot_v : (n,) float

    Returns
    -------
    (n, 3) float

    Examples
    --------
    >>> import numpy as np
    >>> from pvenvmap.geometry.ggx import environment_colour
    >>> white = np.ones((2, 3))
    >>> rim = environment_colour(white, white, base=(0, 0, 0), metallic=0.0, roughness=0.0,
    ...                          n_dot_v=np.array([1.0, 0.05]))
    >>> bool(rim[1, 0] > 3 * rim[0, 0])  # a black dielectric's Fresnel rim
    True
    """
    env = np.asarray(env, dtype=float) ** 2.2
    irradiance = np.asarray(irradiance, dtype=float) ** 2.2
    albedo = np.asarray(base, dtype=float)
    n_dot_v = np.clip(np.asarray(n_dot_v, dtype=float), 1e-5, 1.0)[:, None]
    f0 = DIELECTRIC_F0 + (albedo - DIELECTRIC_F0) * metallic
    f90 = np.clip(f0 @ np.full(3, 50.0 * 0.33), 0.0, 1.0)
    f90 = f90 + (1.0 - f90) * metallic
    scale, bias = env_brdf(roughness, n_dot_v)
    diffuse = (1.0 - metallic) * (1.0 - DIELECTRIC_F0) * albedo
    fr = np.maximum(1.0 - roughness, f0) - f0
    k_s = f0 + fr * (1.0 - n_dot_v) ** 5
    fss_ess = k_s * scale + f90 * bias
    e_ms = 1.0 - (scale + bias)
    f_avg = f0 + (1.0 - f0) / 21.0
    fms_ems = e_ms * fss_ess * f_avg / np.maximum(1.0 - f_avg * e_ms, 1e-5)
    k_d = diffuse * (1.0 - fss_ess - fms_ems)
    colour = fss_ess * env + (fms_ems + k_d) * irradiance
    return np.clip(colour, 0.0, None) ** (1.0 / 2.2)


def lobe_offsets(roughness: float, count: int = 32, *, limit: float = 3.0) -> np.ndarray:
    """(count, 3) float: the lobe about +z as image-plane offsets and weights.

    Each row is ``(l_x / l_z, l_y / l_z, weight)`` for one of the split-sum lobe's
    directions (:func:`lobe_directions`, Hammersley points), the offsets clipped to
    ``limit`` times their RMS (GGX's long tail would reach across the image).  A flat
    mirror's view blurs its image by these offsets, scaled to pixels
    (:mod:`pvenvmap.render.planar_blur`).

    Examples
    --------
    >>> from pvenvmap.geometry.ggx import lobe_offsets
    >>> offsets = lobe_offsets(0.5)
    >>> offsets.shape, round(float(offsets[:, 2].sum()), 6)
    ((32, 3), 1.0)
    """
    directions, weights = lobe_directions(roughness, count)
    tangent = directions[:, :2] / directions[:, 2:3]
    length = np.linalg.norm(tangent, axis=1, keepdims=True)
    typical = float(np.median(length)) or 1.0
    tangent *= np.minimum(1.0, limit * typical / np.maximum(length, 1e-12))
    out = np.zeros((count, 3))
    out[: len(tangent), :2] = tangent
    out[: len(tangent), 2] = weights
    return out

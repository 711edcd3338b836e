"""Direction-encoded skies for measuring the direction a reflection looked up.

An 8-bit colour ``(1 + d) / 2`` resolves a direction to about 0.45 degrees
(p99), no better than one texel of a 256-px face, so it cannot show whether
a method meets a one-texel target.  :func:`add_direction_sky` colours a sky
sphere per fragment (exactly, no mesh interpolation) with either that coarse
code or a triangle wave of it, ``tri(K (1 + d) / 2)``, which is continuous
(so texture filtering stays honest) and ``2K`` times steeper.
:func:`decode_two_pass` combines the two images: the coarse one picks the
wave's branch, the fine one gives the digits.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


WAVE_PERIODS = 4
"""``K``: periods of the fine code's triangle wave over the full range."""


def triangle_wave(x: ArrayLike) -> np.ndarray:
    """``tri(x)``: 0 at even integers, 1 at odd ones, linear between."""
    saw = np.mod(np.asarray(x, float), 2.0)
    return np.where(saw <= 1.0, saw, 2.0 - saw)


def decode_two_pass(coarse, fine, periods: int = WAVE_PERIODS) -> np.ndarray:
    """Directions from a coarse and a fine image of the same pixels.

    Parameters
    ----------
    coarse, fine : (n, 3) float
        Colours in [0, 1].

    Returns
    -------
    (n, 3) float
        Unit directions.
    """
    x0 = periods * np.asarray(coarse, float)
    f = np.asarray(fine, float)
    base = 2.0 * np.floor(x0 / 2.0)
    candidates = np.stack([base + f, base + 2.0 - f, base - 2.0 + 2.0 - f, base + 2.0 + f], axis=0)
    best = np.argmin(np.abs(candidates - x0[None]), axis=0)
    x = np.take_along_axis(candidates, best[None], axis=0)[0]
    d = 2.0 * (x / periods) - 1.0
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def add_direction_sky(plotter, *, code: str, center=(0.0, 0.0, 0.0), radius: float = 40.0):
    """Add a sky sphere whose colour encodes the direction from ``center``.

    Parameters
    ----------
    plotter : pyvista.Plotter
    code : {"coarse", "fine"}
    center : (3,) float
    radius : float

    Returns
    -------
    pyvista.Actor
    """
    import pyvista as pv

    if code not in ("coarse", "fine"):
        raise ValueError(f"code must be 'coarse' or 'fine', got {code!r}")
    sky = pv.Sphere(radius=radius, center=center, theta_resolution=90, phi_resolution=90)
    actor = plotter.add_mesh(sky, color="white", lighting=False)
    c = ", ".join(f"{float(v):.9g}" for v in center)
    encode = (
        "vec3 pvSkyCode = 0.5 + 0.5 * pvSkyDir;"
        if code == "coarse"
        else (
            f"vec3 pvSkySaw = mod({WAVE_PERIODS:.1f} * (0.5 + 0.5 * pvSkyDir), 2.0);\n"
            "  vec3 pvSkyCode = mix(pvSkySaw, 2.0 - pvSkySaw, step(1.0, pvSkySaw));"
        )
    )
    shader = actor.GetShaderProperty()
    shader.AddVertexShaderReplacement(
        "//VTK::Normal::Dec", True, "//VTK::Normal::Dec\nout vec3 pvSkyPosition;", False
    )
    shader.AddVertexShaderReplacement(
        "//VTK::Normal::Impl", True, "//VTK::Normal::Impl\n  pvSkyPosition = vertexMC.xyz;", False
    )
    shader.AddFragmentShaderReplacement(
        "//VTK::Normal::Dec", True, "//VTK::Normal::Dec\nin vec3 pvSkyPosition;", False
    )
    shader.AddFragmentShaderReplacement(
        "//VTK::Light::Impl",
        True,
        "//VTK::Light::Impl\n"
        f"  vec3 pvSkyDir = normalize(pvSkyPosition - vec3({c}));\n  {encode}\n"
        "  gl_FragData[0] = vec4(pvSkyCode, 1.0);",
        False,
    )
    return actor

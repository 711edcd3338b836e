"""Error metrics over a reflector's pixels (pure numpy).

Colours are floats in [0, 1].  Bands are of the reflection angle: the angle
(degrees) of the eye-space mirror direction from the view axis (+z, towards
the viewer), so 0 is a reflection straight back at the camera and 180 the
grazing rim of a sphere map.
"""

from __future__ import annotations

import itertools
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


BAND_EDGES = np.arange(0.0, 181.0, 30.0)
"""Default reflection-angle bands: 0-30, 30-60, ..., 150-180 degrees."""

WRONG_PIXEL_THRESHOLD = 0.1
"""A pixel is wrong when a channel is off by more than this."""


def mean_color_error(rendered: ArrayLike, truth: ArrayLike) -> float:
    """Mean absolute channel error.

    Parameters
    ----------
    rendered, truth : (n, 3) float
    """
    return float(np.mean(np.abs(np.asarray(rendered, float) - np.asarray(truth, float))))


def psnr(rendered: ArrayLike, truth: ArrayLike) -> float:
    """Peak signal-to-noise ratio in dB (peak 1.0); ``inf`` when identical."""
    mse = float(np.mean((np.asarray(rendered, float) - np.asarray(truth, float)) ** 2))
    return float("inf") if mse == 0.0 else float(10.0 * np.log10(1.0 / mse))


def wrong_fraction(
    rendered: ArrayLike, truth: ArrayLike, threshold: float = WRONG_PIXEL_THRESHOLD
) -> float:
    """Fraction of pixels with any channel off by more than ``threshold``."""
    diff = np.abs(np.asarray(rendered, float) - np.asarray(truth, float)).max(axis=1)
    return float(np.mean(diff > threshold))


def decode_direction(colors: ArrayLike) -> np.ndarray:
    """Directions from a direction-encoded colour ``(1 + d) / 2``.

    Parameters
    ----------
    colors : (n, 3) float

    Returns
    -------
    (n, 3) float
        Unit vectors.
    """
    d = 2.0 * np.asarray(colors, float) - 1.0
    norm = np.linalg.norm(d, axis=1, keepdims=True)
    return d / np.where(norm > 0, norm, 1.0)


def angular_error_degrees(looked_up: ArrayLike, expected: ArrayLike) -> np.ndarray:
    """Angle (degrees) between two sets of directions.

    Parameters
    ----------
    looked_up, expected : (n, 3) float
    """
    a = np.asarray(looked_up, float)
    b = np.asarray(expected, float)
    a = a / np.linalg.norm(a, axis=1, keepdims=True)
    b = b / np.linalg.norm(b, axis=1, keepdims=True)
    # atan2 of |a x b| and a.b stays accurate for tiny angles, unlike acos.
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.sum(a * b, axis=1)))


def by_band(values: ArrayLike, angles: ArrayLike, edges=BAND_EDGES, reducer=np.mean) -> list[float]:
    """Reduce ``values`` within each band of ``angles``.

    Parameters
    ----------
    values, angles : (n,) float
    edges : (k + 1,) float
    reducer : callable
        For example ``np.mean`` or ``lambda v: np.percentile(v, 99)``.

    Returns
    -------
    list of float
        One per band; NaN where a band is empty.
    """
    values = np.asarray(values, float)
    angles = np.asarray(angles, float)
    out = []
    for lo, hi in itertools.pairwise(edges):
        sel = (angles >= lo) & (angles < hi if hi < edges[-1] else angles <= hi)
        out.append(float(reducer(values[sel])) if sel.any() else float("nan"))
    return out


def summarize(
    rendered: ArrayLike, truth: ArrayLike, angles: ArrayLike, *, angular: ArrayLike | None = None
) -> dict:
    """All metrics, overall and per band.

    Parameters
    ----------
    rendered, truth : (n, 3) float
        Reflector pixels.
    angles : (n,) float
        Reflection angle of each pixel (degrees).
    angular : (n,) float, optional
        Angular error of each pixel (degrees), from a direction-encoded scene.

    Returns
    -------
    dict
        ``mean_error``, ``psnr``, ``wrong_fraction``, the same ``*_by_band``,
        and with ``angular``: ``angular_p50/p95/p99`` overall and by band.
    """
    rendered = np.asarray(rendered, float)
    truth = np.asarray(truth, float)
    diff = np.abs(rendered - truth)
    out = {
        "pixels": len(rendered),
        "mean_error": mean_color_error(rendered, truth),
        "psnr": psnr(rendered, truth),
        "wrong_fraction": wrong_fraction(rendered, truth),
        "band_edges": [float(e) for e in BAND_EDGES],
        "mean_error_by_band": by_band(diff.mean(axis=1), angles),
        "wrong_fraction_by_band": by_band(
            (diff.max(axis=1) > WRONG_PIXEL_THRESHOLD).astype(float), angles
        ),
        "psnr_by_band": by_band(
            (diff**2).mean(axis=1),
            angles,
            reducer=lambda v: float("inf") if v.mean() == 0 else 10 * np.log10(1 / v.mean()),
        ),
    }
    if angular is not None:
        angular = np.asarray(angular, float)
        for q in (50, 95, 99):
            out[f"angular_p{q}"] = (
                float(np.percentile(angular, q)) if len(angular) else float("nan")
            )
            out[f"angular_p{q}_by_band"] = by_band(
                angular, angles, reducer=lambda v, q=q: np.percentile(v, q)
            )
    return out

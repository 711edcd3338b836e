"""Where an environment map cannot be right, and the warnings that say so.

Every check here is pure numpy (and trimesh for the self-visibility rays).
The thresholds come from the failure-regime study (docs/accuracy.md).
"""

from __future__ import annotations

import contextlib
import sys
import warnings

import numpy as np

NEAR_RATIO = 2.0
"""An object whose surface comes within this many reflector radii of the
centroid shows with a visible parallax error.  Measured (docs/accuracy.md):
13% wrong pixels at 1.5 radii, 7% at 3, against a 5% floor at 8 radii."""


class ReflectionAccuracyWarning(UserWarning):
    """A reflection is drawn, but the scene is one where the method is known to err."""


def bounds_distance(point, bounds) -> float:
    """Distance from ``point`` to an axis-aligned box (0 inside; inf if empty)."""
    c = np.asarray(point, dtype=float)
    lo, hi = np.array(bounds[0::2], float), np.array(bounds[1::2], float)
    if not np.all(np.isfinite(lo)) or np.any(lo > hi):
        return np.inf
    return float(np.linalg.norm(np.clip(c, lo, hi) - c))


def self_visibility(
    vertices, faces, normals, *, closed: bool, samples: int = 400, seed: int = 0, cast=None
) -> float:
    """Fraction of mirror rays off the surface that hit the surface again.

    A convex reflector scores 0; a concave one (a bowl, a torus's inner
    side) sees itself, which an environment map captured with the reflector
    hidden cannot show.

    Parameters
    ----------
    vertices : (v, 3) float
    faces : (f, 3) int
    normals : (v, 3) float
        Outward normals.
    closed : bool
        A closed surface is seen from outside only; an open shell (a bowl)
        from both sides, so rays leave along both.
    samples : int
    seed : int
    cast : callable, optional
        ``cast(origins, directions) -> (n,) bool``: whether each ray hits the
        surface.  Defaults to trimesh (:mod:`pvenvmap.raycast`); the renderer
        passes VTK's cell locator, which needs no extra import.

    Returns
    -------
    float
    """
    vertices = np.asarray(vertices, float)
    normals = np.asarray(normals, float)
    if len(vertices) == 0:
        return 0.0
    if cast is None:
        from . import raycast  # trimesh: imported on first use, not with pvenvmap

        mesh = raycast.make_mesh(vertices, faces)

        def cast(o, d):
            return raycast.first_hits(mesh, o, d).hit

    # Evenly spaced vertices and a fixed hash for the tilts: deterministic, and
    # numpy.random (16 ms to import) stays off the first frame.
    pick = np.unique(np.linspace(0, len(vertices) - 1, min(samples, len(vertices))).astype(int))
    scale = float(np.linalg.norm(vertices.max(axis=0) - vertices.min(axis=0)))
    hits = 0
    n = normals[pick] / np.linalg.norm(normals[pick], axis=1, keepdims=True)
    sides = (1.0,) if closed else (1.0, -1.0)
    for sign in sides:
        origins = vertices[pick] + sign * n * 1e-4 * scale
        directions = sign * n
        # cast along directions spread around the normal, as reflections are
        k = np.arange(directions.size, dtype=float).reshape(directions.shape) + seed + sign
        tilt = (np.modf(np.sin(k * 12.9898) * 43758.5453)[0]) * 0.5
        directions = (
            directions + tilt - np.sum(tilt * directions, axis=1, keepdims=True) * directions
        )
        directions /= np.linalg.norm(directions, axis=1, keepdims=True)
        hits += int(np.sum(cast(origins, directions)))
    return hits / (len(sides) * len(pick))


def user_stacklevel() -> int:
    """``stacklevel`` for ``warnings.warn`` that names the caller's own line.

    Counts the frames above the caller that belong to pvenvmap or pyvista
    (a warning raised while rendering would otherwise point inside them).
    """
    level, frame = 1, sys._getframe(1)
    while frame is not None and frame.f_globals.get("__name__", "").split(".")[0] in (
        "pvenvmap",
        "pyvista",
    ):
        frame, level = frame.f_back, level + 1
    return level


@contextlib.contextmanager
def quiet_accuracy_warnings():
    """Silence :class:`ReflectionAccuracyWarning` (the benchmarks measure the
    failing regimes on purpose)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ReflectionAccuracyWarning)
        yield

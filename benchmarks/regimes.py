"""Measure every failure regime for every method; print the docs' markdown table.

    python benchmarks/regimes.py > regimes.md

Uses the same scenes and checks as tests/test_regimes.py and
tests/test_render_room.py, over all methods.
"""

from __future__ import annotations

import os
import sys
import warnings

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

import numpy as np
import pyvista as pv

import pvenvmap
from pvenvmap import measure, scenes
from pvenvmap.diagnostics import ReflectionAccuracyWarning
from tests.test_regimes import near_object_error
from tests.test_render_room import CAMERAS, HALF, match_fraction, room_plotter
from tests.test_seams import border_errors

warnings.simplefilter("ignore", ReflectionAccuracyWarning)
METHODS = pvenvmap.METHODS


def scaled_room(method, scale):
    pl = pv.Plotter(off_screen=True, window_size=(160, 160))
    pl.background_color = (0.0, 0.0, 0.0)
    for actor in scenes.add_room(pl, half_size=HALF):
        actor.scale = (scale, scale, scale)
    reflector = pl.add_mesh(
        pv.Sphere(radius=1.0, theta_resolution=90, phi_resolution=90),
        dynamic_reflection={"resolution": 128, "method": method},
    )
    reflector.scale = (scale, scale, scale)
    eye, focus, up = CAMERAS[1]
    pl.camera_position = [tuple(scale * np.array(eye)), focus, up]
    pl.camera.clipping_range = (0.5 * scale, 40 * scale)
    fraction, _ = match_fraction(pl, reflector, bounds=scenes.room_bounds(HALF) * scale)
    pl.close()
    return fraction


def concave(method):
    pl = measure.new_plotter(160)
    scenes.add_room(pl, half_size=HALF)
    bowl = pv.Sphere(radius=1.5, start_phi=70, end_phi=180, theta_resolution=90, phi_resolution=90)
    pl.add_mesh(bowl.rotate_x(80), dynamic_reflection={"resolution": 128, "method": method})
    pl.camera_position = [(0.6, -4.2, 1.6), (0, 0, 0), (0, 0, 1)]
    image = pl.screenshot() / 255.0
    surface, _ = measure.error_against_truth(image, pl, mode="surface")
    centroid, _ = measure.error_against_truth(image, pl, mode="centroid")
    pl.close()
    return surface["wrong_fraction"], centroid["wrong_fraction"]


def non_uniform(method):
    pl, reflector = room_plotter(method=method)
    reflector.scale = (1.6, 1.0, 0.6)
    pl.camera_position = CAMERAS[1]
    fraction, _ = match_fraction(pl, reflector)
    pl.close()
    return fraction


def main():
    rows = {m: {} for m in METHODS}
    for m in METHODS:
        a = measure.angular_errors(method=m, resolution=256, window=400)
        rows[m]["rim p99 (0-30 / 150-180 deg)"] = (
            f"{a['angular_p99_by_band'][0]:.2f} / {a['angular_p99_by_band'][-1]:.2f} deg"
        )
        if m != "pbr_static":
            fixed, _ = border_errors(True, 32) if m == "spheremap" else (None, None)
            if fixed is not None:
                broken, _ = border_errors(False, 32)
                rows[m]["seam: border pixels off by >0.15 (fix on / off)"] = (
                    f"{np.mean(fixed > 0.15):.1%} / {np.mean(broken > 0.15):.1%}"
                )
        near = [near_object_error(r, m)[0] for r in (1.5, 3.0, 8.0)]
        rows[m]["near object at 1.5 / 3 / 8 radii: wrong px"] = " / ".join(f"{v:.1%}" for v in near)
        surface, centroid = concave(m)
        rows[m]["concave bowl: wrong px vs true mirror (vs centroid truth)"] = (
            f"{surface:.1%} ({centroid:.1%})"
        )
        rows[m]["scale 1e-6 / 1e7: matching px"] = (
            f"{scaled_room(m, 1e-6):.2%} / {scaled_room(m, 1e7):.2%}"
        )
        rows[m]["non-uniform scale (1.6, 1, 0.6): matching px"] = f"{non_uniform(m):.2%}"
    keys = list(dict.fromkeys(k for r in rows.values() for k in r))
    print("| regime | " + " | ".join(METHODS) + " |")
    print("| --- |" + " --- |" * len(METHODS))
    for k in keys:
        print(f"| {k} | " + " | ".join(rows[m].get(k, "n/a") for m in METHODS) + " |")


if __name__ == "__main__":
    main()

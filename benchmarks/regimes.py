"""Measure every failure regime for every method; print the docs' markdown table.

    python benchmarks/regimes.py > regimes.md

Uses the same measurements as the tests (:mod:`pvenvmap.tools.regimes`), over
all methods.
"""

from __future__ import annotations

import os
import sys
import warnings

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np
from tqdm import tqdm

import pvenvmap
from pvenvmap.diagnostics import ReflectionAccuracyWarning
from pvenvmap.tools import measure
from pvenvmap.tools.regimes import (
    concave_bowl_errors,
    near_object_error,
    non_uniform_fraction,
    scaled_room_fraction,
    seam_errors,
)

warnings.simplefilter("ignore", ReflectionAccuracyWarning)
METHODS = pvenvmap.methods.ENVIRONMENT_METHODS


def main():
    rows = {m: {} for m in METHODS}
    for m in tqdm(METHODS, desc="regimes", unit="method", file=sys.stderr):
        a = measure.angular_errors(method=m, resolution=256, window=400)
        rows[m]["rim p99 (0-30 / 150-180 deg)"] = (
            f"{a['angular_p99_by_band'][0]:.2f} / {a['angular_p99_by_band'][-1]:.2f} deg"
        )
        if m != "pbr_static":
            fixed, _ = seam_errors(True, 32) if m == "spheremap" else (None, None)
            if fixed is not None:
                broken, _ = seam_errors(False, 32)
                rows[m]["seam: border pixels off by >0.15 (fix on / off)"] = (
                    f"{np.mean(fixed > 0.15):.1%} / {np.mean(broken > 0.15):.1%}"
                )
        near = [near_object_error(r, m)[0] for r in (1.5, 3.0, 8.0)]
        rows[m]["near object at 1.5 / 3 / 8 radii: wrong px"] = " / ".join(f"{v:.1%}" for v in near)
        surface, centroid = concave_bowl_errors(m)
        rows[m]["concave bowl: wrong px vs true mirror (vs centroid truth)"] = (
            f"{surface:.1%} ({centroid:.1%})"
        )
        rows[m]["scale 1e-6 / 1e7: matching px"] = (
            f"{scaled_room_fraction(1e-6, m):.2%} / {scaled_room_fraction(1e7, m):.2%}"
        )
        rows[m]["non-uniform scale (1.6, 1, 0.6): matching px"] = f"{non_uniform_fraction(m):.2%}"
    keys = list(dict.fromkeys(k for r in rows.values() for k in r))
    print("| regime | " + " | ".join(METHODS) + " |")
    print("| --- |" + " --- |" * len(METHODS))
    for k in keys:
        print(f"| {k} | " + " | ".join(rows[m].get(k, "n/a") for m in METHODS) + " |")


if __name__ == "__main__":
    main()

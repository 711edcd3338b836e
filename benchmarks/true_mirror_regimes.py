"""Where the true-mirror methods break: the stability rows of docs/accuracy.md.

    python benchmarks/true_mirror_regimes.py

Planar: grazing views and a camera close to the plane (against the mirror
image drawn directly).  Localized: a thin occluder the march can step over,
and hits the capture point cannot see (against the ray-traced truth).
"""

from __future__ import annotations

import math
import os
import warnings

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import pyvista as pv

from pvenvmap import ReflectionAccuracyWarning
from pvenvmap.tools import measure, regimes, scenes

warnings.simplefilter("ignore", ReflectionAccuracyWarning)


def planar_rows() -> None:
    floor = pv.Plane(i_size=9, j_size=9)
    for elevation in (30.0, 10.0, 3.0):
        e = math.radians(elevation)
        camera = ((9.0 * math.cos(e), 0.0, 9.0 * math.sin(e)), (0.0, 0.0, 0.3), (0.0, 0.0, 1.0))
        r = regimes.planar_mirror_error(floor, camera=camera)
        print(
            f"planar, camera {elevation:g} deg above the plane: "
            f"{r['psnr']:.1f} dB, {100 * r['wrong_fraction']:.1f}% wrong, {r['pixels']} px"
        )
    for height in (1.0, 0.2, 0.05):
        camera = ((2.5, -2.5, height), (0.0, 1.0, 0.5), (0.0, 0.0, 1.0))
        r = regimes.planar_mirror_error(floor, camera=camera)
        print(
            f"planar, camera {height:g} above the plane: "
            f"{r['psnr']:.1f} dB, {100 * r['wrong_fraction']:.1f}% wrong, {r['pixels']} px"
        )


def thin_occluder(thickness: float, method: str) -> dict:
    pl = measure.new_plotter(160)
    try:
        pl.background_color = (0.0, 0.0, 0.0)
        scenes.add_room(pl, half_size=10.0)
        panel = pv.Cube(center=(2.2, 0, 0), x_length=thickness, y_length=2.5, z_length=2.5)
        pl.add_mesh(panel, color="white", lighting=False)
        pl.add_mesh(pv.Sphere(radius=1.0), dynamic_reflection={"method": method, "resolution": 128})
        pl.camera_position = [(3.0, -3.0, 0.5), (0, 0, 0), (0, 0, 1)]
        image = pl.screenshot() / 255.0
        summary, _ = measure.error_against_truth(image, pl, mode="surface")
    finally:
        pl.close()
    return summary


if __name__ == "__main__":
    planar_rows()
    for thickness in (0.5, 0.05, 0.005):
        for method in ("cubemap", "localized"):
            s = thin_occluder(thickness, method)
            print(
                f"{method}, a panel {thickness:g} thick at 1.7 radii: "
                f"{s['psnr']:.1f} dB, {100 * s['wrong_fraction']:.1f}% wrong"
            )

"""
A mirror in an environment texture
==================================

A sphere and a torus reflecting an environment texture set with PyVista's own
``set_environment_texture``, beside VTK's own PBR mirror of the same texture.

Run it as::

    python examples/environment_texture.py [--output PATH] [--quick]

The texture is made here (a sky over a checkered ground, as an equirectangular image), so
the example needs no download.  The live mirror shows it as VTK's PBR mirror does, and
also reflects the objects beside it, which the environment texture cannot.
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np
import pyvista as pv

import pvenvmap  # noqa: F401  (enables dynamic_reflection=)


def sky_texture(width: int = 512) -> pv.Texture:
    """An equirectangular sky: a blue gradient above, a checkered ground below."""
    height = width // 2
    v, u = np.mgrid[0:height, 0:width]
    image = np.zeros((height, width, 3), np.uint8)
    above = v < height // 2  # row 0 is the top of the image
    t = v / (height / 2)
    image[above] = np.stack([40 + 120 * t, 90 + 110 * t, 200 + 40 * t], axis=-1)[above]
    checker = ((u // (width // 32)) + (v // (height // 16))) % 2
    image[~above] = np.where(checker[..., None], (200, 190, 170), (90, 70, 60))[~above]
    texture = pv.Texture(image)
    texture.mipmap = texture.interpolate = True
    return texture


def build(*, quick: bool) -> pv.Plotter:
    pl = pv.Plotter(off_screen=True, window_size=(360, 180) if quick else (1200, 600))
    pl.set_environment_texture(sky_texture(256 if quick else 1024))
    pl.renderer.SetEnvironmentUp(0.0, 0.0, 1.0)  # the texture's up, in this z-up scene
    pl.renderer.SetEnvironmentRight(1.0, 0.0, 0.0)
    if quick:  # VTK's own prefilter, at its defaults, takes half a minute on a software GL
        pl.renderer.GetEnvMapPrefiltered().SetPrefilterMaxSamples(32)
        pl.renderer.GetEnvMapIrradiance().SetIrradianceSize(8)
        pl.renderer.SetUseSphericalHarmonics(False)
    pl.add_mesh(
        pv.Sphere(center=(-1.5, 0, 0), radius=1.0, theta_resolution=80, phi_resolution=80),
        dynamic_reflection=True,
    )
    pl.add_mesh(
        pv.ParametricTorus(ringradius=0.7, crosssectionradius=0.3).translate((0.2, 0, 0)),
        dynamic_reflection=True,
    )
    vtk_mirror = pv.Sphere(center=(2.2, 0, 0), radius=1.0, theta_resolution=80, phi_resolution=80)
    pl.add_mesh(vtk_mirror, pbr=True, metallic=1.0, roughness=0.0)
    pl.add_text("live mirrors | VTK's PBR", font_size=10)
    pl.camera_position = [(0.0, -7.0, 1.5), (0.3, 0.0, 0.0), (0.0, 0.0, 1.0)]
    return pl


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description="Mirrors in an environment texture.")
    parser.add_argument("--output", default="environment_texture.png")
    parser.add_argument("--quick", action="store_true", help="a small texture and window")
    args = parser.parse_args(argv)
    pl = build(quick=args.quick)
    pl.show(screenshot=args.output)  # renders, saves and closes
    print("wrote", args.output)


if __name__ == "__main__":
    main()

"""
How the sphere map is made
==========================

The seed's three stages (SGI Performer's EnvMap demo, 1998), drawn by the code
that runs them:

1. the scene rendered into six cube faces from the mirror's centre, packed 2x3
   into one texture (the *atlas*);
2. the *disc mesh*: a meshed cube inflated to the unit sphere and flattened to a
   disc whose radius is ``sin(theta / 2)`` (``theta``: the angle from the view
   axis), textured with the atlas and rendered into the *sphere map*;
3. the mirror textured with the sphere map through eye-space ``GL_SPHERE_MAP``
   coordinates.

Run ``python examples/seed_stages.py [--output PATH] [--quick]``; it writes the
four panels as one PNG.
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pyvista as pv

import pvenvmap  # noqa: F401  (enables dynamic_reflection=)
from pvenvmap.geometry.cube import FACE_NAMES
from pvenvmap.geometry.spheremap import disc_mesh


def build(*, quick: bool = False) -> tuple[pv.Plotter, pv.Actor]:
    """A mirror sphere among coloured objects, drawn with the seed's method."""
    size = (320, 240) if quick else (640, 480)
    pl = pv.Plotter(off_screen=True, window_size=size)
    pl.set_background("#87a8d0")
    pl.add_mesh(pv.Plane(center=(0, 0, -2.5), i_size=16, j_size=16), color="#505060")
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="tomato")
    pl.add_mesh(pv.Cone(center=(-3, 0.5, 0), direction=(0, 0, 1), height=2), color="gold")
    pl.add_mesh(pv.Cylinder(center=(0, 3, 0), direction=(0, 0, 1), radius=0.7), color="seagreen")
    mirror = pl.add_mesh(
        pv.Sphere(radius=1.0, theta_resolution=64, phi_resolution=64),
        dynamic_reflection={"method": "spheremap", "resolution": 64 if quick else 256},
    )
    pl.camera_position = [(6.0, -5.5, 3.0), (0, 0, 0), (0, 0, 1)]
    return pl, mirror


def draw_disc_mesh(ax: plt.Axes, *, subdivisions: int = 6) -> None:
    """Stage 2's mesh, each triangle coloured by the cube face it samples."""
    mesh = disc_mesh(subdivisions=subdivisions)
    colours = plt.get_cmap("tab10")(np.arange(len(FACE_NAMES)))
    face_of_triangle = mesh.face[mesh.triangles[:, 0]]
    xy = mesh.points[:, :2]
    for face, name in enumerate(FACE_NAMES):
        triangles = mesh.triangles[face_of_triangle == face]
        ax.tripcolor(
            xy[:, 0],
            xy[:, 1],
            triangles,
            facecolors=np.full(len(triangles), face),
            cmap=matplotlib.colors.ListedColormap(colours),
            vmin=-0.5,
            vmax=5.5,
            edgecolors="k",
            linewidth=0.2,
        )
        ax.plot([], [], "s", color=colours[face], label=name)
    ax.add_patch(plt.Circle((0, 0), 1.0, fill=False, lw=1.5, color="k"))
    ax.set_aspect("equal")
    ax.set_xlim(-1.1, 1.1)
    ax.set_ylim(-1.1, 1.1)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, 0.0), fontsize=7, ncol=3, frameon=False)


def figure(pl: pv.Plotter, mirror: pv.Actor) -> plt.Figure:
    """The four panels: the atlas, the disc mesh, the sphere map and the result."""
    result = pl.screenshot()  # the first render captures the faces and makes the map
    stages = pl.reflections[mirror].images()
    fig, axes = plt.subplots(1, 4, figsize=(14, 4.2))
    axes[0].imshow(stages["atlas"])
    axes[0].set_title("1. six faces, packed 2x3")
    draw_disc_mesh(axes[1])
    axes[1].set_title("2. the disc mesh (coloured by face)")
    axes[2].imshow(stages["sphere_map"])
    axes[2].set_title("2. the sphere map it renders")
    axes[3].imshow(result)
    axes[3].set_title("3. the mirror, textured with it")
    for ax in axes:
        ax.set_xticks([])
        ax.set_yticks([])
    fig.tight_layout()
    return fig


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description="The seed's three stages, as figures.")
    parser.add_argument("--output", default="seed_stages.png")
    parser.add_argument("--quick", action="store_true", help="a small window and faces")
    args = parser.parse_args(argv)
    pl, mirror = build(quick=args.quick)
    fig = figure(pl, mirror)
    fig.savefig(args.output, dpi=100)
    pl.close()
    print("wrote", args.output)


if __name__ == "__main__":
    main()

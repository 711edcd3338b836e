"""What a rough material costs the default reflection: ``pvenvmap bench``'s glossy ratios.

The default (``dynamic_reflection=True``) on a white PBR metal sphere among coloured objects
on a floor,
640x480, as a mirror (roughness 0) and as a rough metal (roughness 0.3), plotters interleaved
frame by frame: an update frame moves an object beside it (every map recaptures), an idle
frame changes nothing.  ``benchmarks/glossy_cost.py`` gives the same per method.
"""

from __future__ import annotations

import sys

import numpy as np

from .measure import frame_seconds

ROUGH = 0.3


def material_plotter(material: dict, *, options=True, window=(640, 480)):
    """The benchmark scene with its mirror sphere drawn with ``material`` (``add_mesh``
    keywords: ``pbr``, ``metallic``, ``roughness``) and ``dynamic_reflection=options``,
    after its first frame.

    Returns
    -------
    plotter, the actor an update frame moves, the mirror's DynamicReflection
    """
    import pyvista as pv

    pl = pv.Plotter(off_screen=True, window_size=list(window))
    pl.add_mesh(pv.Plane(center=(0, 0, -1.2), i_size=12, j_size=12), color="tan")
    mover = pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
    pl.add_mesh(pv.Cone(center=(-2.5, 0.5, 0)), color="green")
    pl.add_mesh(pv.Sphere(radius=0.6, center=(0, 2.5, 0)), color="blue")
    mirror = pl.add_mesh(
        pv.Sphere(theta_resolution=80, phi_resolution=80), dynamic_reflection=options, **material
    )
    pl.camera_position = [(0, -7, 3), (0, 0, 0), (0, 0, 1)]
    pl.screenshot()  # the window, the programs
    pl.render()
    return pl, mover, pl.reflections[mirror]


def move(mover, frame: int) -> None:
    """An update frame's change: the object beside the mirror steps to and fro."""
    mover.position = (0.0, 0.05 * (1 if frame % 2 else -1), 0.0)


def glossy_ratios(*, window=(640, 480), rounds: int = 9) -> dict:
    """``glossy_update_over_mirror`` and ``glossy_idle_over_mirror``: the default reflection's
    update and idle frames on a rough metal over the same on a mirror-smooth one (medians of
    per-round ratios)."""
    from tqdm import tqdm

    metal = {"pbr": True, "metallic": 1.0, "color": "white"}
    plotters = {
        name: material_plotter({**metal, "roughness": roughness}, window=window)
        for name, roughness in (("mirror", 0.0), ("glossy", ROUGH))
    }
    times = {(name, kind): [] for name in plotters for kind in ("update", "idle")}
    try:
        for i in tqdm(range(rounds), desc="glossy ratios", unit="round", file=sys.stderr):
            for name, (pl, mover, _) in plotters.items():
                move(mover, i)
                times[name, "update"].append(frame_seconds(pl))
                times[name, "idle"].append(frame_seconds(pl))
    finally:
        for pl, _, _ in plotters.values():
            pl.close()
    t = {key: np.asarray(v) for key, v in times.items()}
    return {
        "glossy_update_over_mirror": float(
            np.median(t["glossy", "update"] / t["mirror", "update"])
        ),
        "glossy_idle_over_mirror": float(np.median(t["glossy", "idle"] / t["mirror", "idle"])),
    }

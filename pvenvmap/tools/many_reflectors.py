"""Sixteen mirror spheres on a floor (640x480): the default against ``spheremap``.

Each variant runs in its own process (the first frame compiles its shaders); the idle,
drag and scripted-orbit frames are medians over a few frames, over the same scene without
reflections in the same process.  ``pvenvmap bench`` reports the default's ratios
(``default_16_first_frame_over_spheremap``, ``default_16_drag_over_plain``) and
``benchmarks/many_reflectors.py`` prints every variant's.
"""

from __future__ import annotations

import numpy as np

from .measure import in_fresh_process, in_turn

SCRIPT = r"""
import json, os, sys, time, warnings
os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
import numpy as np
import pyvista as pv
import pvenvmap
warnings.simplefilter("ignore", pvenvmap.ReflectionAccuracyWarning)
variant = sys.argv[1]
options = {"plain": False, "default": True}.get(variant, {"method": variant})

def scene(options):
    pl = pv.Plotter(off_screen=True, window_size=(640, 480))
    pl.add_mesh(pv.Plane(center=(0, 0, -0.6), i_size=12, j_size=12), color="white")
    pl.add_mesh(pv.Cube(center=(0, 0, 1.5)), color="red")
    for i in range(4):
        for j in range(4):
            sphere = pv.Sphere(radius=0.5, center=(2.0 * i - 3.0, 2.0 * j - 3.0, 0.0))
            pl.add_mesh(sphere, color="lightblue", dynamic_reflection=options)
    pl.camera_position = [(9.0, -11.0, 7.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
    return pl

pl = scene(options)
start = time.perf_counter()
pl.screenshot()
first = time.perf_counter() - start
# imported after the first frame, which is a user's script's: with scipy and trimesh loaded
# (what measure imports) sixteen mirrors' first frame took about a quarter longer
from pvenvmap.tools.measure import frame_seconds
plain = scene(False)
plain.screenshot()
out = {"first_frame": first}
for kind in ("idle", "drag", "orbit"):
    rate = 15.0 if kind == "drag" else 0.0001
    mine, base = [], []
    for p in (pl, plain):
        p.render_window.SetDesiredUpdateRate(rate)
        p.render()
    for _ in range(5):
        for p, samples in ((pl, mine), (plain, base)):
            if kind != "idle":
                p.camera.azimuth += 3.0
            samples.append(frame_seconds(p))
    out[kind] = float(np.median(np.asarray(mine) / np.asarray(base)))
pl.render_window.SetDesiredUpdateRate(0.0001)
pl.close()
plain.close()
print(json.dumps(out))
"""


def run(variant: str) -> dict:
    """One variant's first frame (seconds) and frames over plain ones, in its own process."""
    return in_fresh_process(SCRIPT, variant)


def ratios(*, pairs: int = 3) -> dict:
    """The default's headline ratios with sixteen reflectors (``pvenvmap bench``): medians
    over ``pairs`` pairs of fresh processes, which of the two runs first alternating
    (:func:`~pvenvmap.tools.measure.in_turn`)."""
    first, drag = [], []
    for k in range(pairs):
        runs = {variant: run(variant) for variant in in_turn(("default", "spheremap"), k)}
        first.append(runs["default"]["first_frame"] / runs["spheremap"]["first_frame"])
        drag.append(runs["default"]["drag"])
    return {
        "default_16_first_frame_over_spheremap": float(np.median(first)),
        "default_16_drag_over_plain": float(np.median(drag)),
    }

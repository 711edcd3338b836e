"""Soak: many frames of what scripts do, watching memory, objects, GL errors and speed.

Four phases of ``--frames`` frames each (2,000 by default):

- ``still``: a still camera while two objects move (every frame recaptures);
- ``orbit``: the camera orbits a still scene (every frame recaptures);
- ``cycles``: a reflector added, rendered and removed, every frame;
- ``cycles_unrendered``: a reflector added and removed with no render between.

For each phase it reports the resident memory growth (MB), the
:class:`pvenvmap.DynamicReflection` objects still alive afterwards, the GL
errors seen after frames, and frames per second.  Usage::

    python benchmarks/soak.py [--frames N] [--json PATH]
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import sys
import time

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np
import pyvista as pv
from tqdm import tqdm

import pvenvmap
from pvenvmap.render.framebuffers import gl_errors

PHASES = ("still", "orbit", "cycles", "cycles_unrendered")


def _rss_mb() -> float:
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def _alive() -> int:
    gc.collect()
    return sum(isinstance(o, pvenvmap.DynamicReflection) for o in gc.get_objects())


def _scene():
    pl = pv.Plotter(off_screen=True, window_size=(320, 240))
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    ball = pl.add_mesh(pv.Sphere(center=(0, 2.5, 0), radius=0.5), color="blue")
    box = pl.add_mesh(pv.Cube(center=(-3, 0, 0), x_length=0.5), color="yellow")
    pl.add_mesh(pv.Plane(center=(0, 0, -1.5), i_size=10, j_size=10), color="white")
    pl.add_mesh(pv.Sphere(), dynamic_reflection={"resolution": 64})
    pl.camera_position = [(6, -5, 3), (0, 0, 0), (0, 0, 1)]
    return pl, ball, box


def run(frames: int) -> dict:
    """Run every phase for ``frames`` frames; return the report."""
    report = {}
    for phase in PHASES:
        pl, ball, box = _scene()
        pl.screenshot()
        gc.collect()
        before = _rss_mb()
        errors = 0
        start = time.perf_counter()
        for i in tqdm(range(frames), desc=phase, unit="frame", file=sys.stderr):
            if phase == "still":
                ball.position = (np.sin(i / 20.0), 0.0, 0.0)
                box.orientation = (0.0, 0.0, i % 360)
            elif phase == "orbit":
                pl.camera.azimuth += 1.0
            elif phase.startswith("cycles"):
                actor = pl.add_mesh(
                    pv.Sphere(center=(0, -2, 0), radius=0.4), dynamic_reflection=True
                )
                if phase == "cycles":
                    pl.render()
                pl.remove_actor(actor)
                del actor
            if phase != "cycles_unrendered":
                pl.render()
                errors += len(gl_errors(pl.ren_win))
        elapsed = time.perf_counter() - start
        gc.collect()
        report[phase] = {
            "frames": frames,
            "memory_growth_mb": round(_rss_mb() - before, 1),
            "reflections_alive": _alive() - 1,  # the scene's own mirror
            "gl_errors": errors,
            "frames_per_second": round(frames / elapsed, 1),
        }
        pl.close()
    report["reflections_alive_after_close"] = _alive()
    return report


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=2000, help="frames per phase")
    parser.add_argument("--json", default=None, help="also write the report here")
    args = parser.parse_args(argv)
    if args.frames < 1:
        parser.error("--frames must be at least 1")
    report = run(args.frames)
    text = json.dumps(report, indent=2)
    print(text)
    if args.json:
        with open(args.json, "w") as out:
            out.write(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""What a still, an orbiting and an interactive frame cost under the default and each method,
over a plain frame.

Each variant renders the same scene in its own plotter, its frames interleaved with the
others' (drift in the machine's speed hits all alike); reported are the medians of the
per-round ratios.  Scenes: ``pvenvmap demo``'s (coloured objects on a floor, 1024x768) with
its mirror sphere, and with a million-triangle mirror sphere in its place (the cost of a
per-fragment search grows with the fragments a mesh's tiny triangles make).  Frames:

- ``still``: nothing changes;
- ``orbit``: the camera turns 3 degrees a frame, as a script draws a movie (the still rate);
- ``drag``: the same while the window's ``DesiredUpdateRate`` is 15, as during a mouse drag.

    python benchmarks/still_frames.py [--rounds N]
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np
import pyvista as pv

import pvenvmap  # noqa: F401
from pvenvmap.tools.scenes import add_demo_scene

VARIANTS = {
    "plain": False,
    "default": True,
    "spheremap": {"method": "spheremap"},
    "cubemap": {"method": "cubemap"},
    "localized": {"method": "localized"},
}


def _plotter(options, *, resolution: int) -> pv.Plotter:
    pl = pv.Plotter(off_screen=True, window_size=(1024, 768))
    mirror = pv.Sphere(radius=1.2, theta_resolution=resolution, phi_resolution=resolution // 2)
    if options is True:
        add_demo_scene(pl, mesh=mirror)
    elif options is False:
        pl.reflections.remove(add_demo_scene(pl, mesh=mirror, method="spheremap"))
    else:
        add_demo_scene(pl, mesh=mirror, method=options["method"])
    # close enough that the mirror fills about a fifth of the window
    pl.camera_position = [(3.0, -3.6, 1.6), (0.0, 0.0, -0.2), (0.0, 0.0, 1.0)]
    pl.screenshot()
    pl.render()
    return pl


def _frame(pl: pv.Plotter) -> float:
    start = time.perf_counter()
    pl.render()
    pl.render_window.WaitForCompletion()
    return time.perf_counter() - start


def measure(resolution: int, rounds: int, frame: str) -> dict:
    plotters = {name: _plotter(o, resolution=resolution) for name, o in VARIANTS.items()}
    if frame == "drag":
        for pl in plotters.values():
            pl.render_window.SetDesiredUpdateRate(15.0)
    times = {name: [] for name in plotters}
    try:
        for _ in range(rounds):
            for name, pl in plotters.items():
                if frame != "still":
                    pl.camera.azimuth += 3.0
                times[name].append(_frame(pl))
    finally:
        for pl in plotters.values():
            pl.close()
    t = {k: np.asarray(v) for k, v in times.items()}
    out = {"plain_ms": float(np.median(t["plain"]) * 1000)}
    for name in VARIANTS:
        if name != "plain":
            out[f"{name}_over_plain"] = float(np.median(t[name] / t["plain"]))
    out["default_over_spheremap"] = float(np.median(t["default"] / t["spheremap"]))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=9)
    args = parser.parse_args()
    for resolution, label in ((96, "demo scene"), (1000, "demo scene, 1M-triangle mirror")):
        for frame in ("still", "orbit", "drag"):
            result = measure(resolution, args.rounds, frame)
            ratios = ", ".join(f"{k} {v:.2f}" for k, v in result.items() if k != "plain_ms")
            print(f"{label}, {frame}: plain {result['plain_ms']:.0f} ms; {ratios}", flush=True)


if __name__ == "__main__":
    main()

"""Cost of the stage-2 disc pass (and of one update) in a live frame, A/B across source trees.

python benchmarks/disc_pass.py                        # this checkout
python benchmarks/ab.py benchmarks/disc_pass.py DIR   # against another, paired

The disc pass is timed inside live frames of the benchmark scene (640x480,
256-px faces), synchronised with ``WaitForCompletion`` on both sides; whole
frames and six bare faces are timed as ``pvenvmap bench`` does.
"""

from __future__ import annotations

import json
import os
import sys
import time

import numpy as np


def live_plotter(options: dict):
    """The benchmark scene with one live reflector whose disc passes are timed.

    Returns the plotter, the reflection and the list each disc pass appends
    its seconds to (synchronised on both sides: the faces before it are
    finished, and so is the pass itself when the clock stops).
    """
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    import warnings

    from pvenvmap.diagnostics import ReflectionAccuracyWarning
    from pvenvmap.tools import bench
    from pvenvmap.tools.measure import new_plotter

    warnings.simplefilter("ignore", ReflectionAccuracyWarning)
    pl = new_plotter(1)
    pl.window_size = [640, 480]
    bench.environment(pl)
    bench._reflector(pl, options)
    reflection = next(iter(pl.reflections))
    remap, window = reflection.method.remap, pl.render_window
    disc: list[float] = []
    render = remap.render

    def timed_render(*args, **kwargs):
        window.WaitForCompletion()
        start = time.perf_counter()
        render(*args, **kwargs)
        window.WaitForCompletion()
        disc.append(time.perf_counter() - start)

    remap.render = timed_render
    pl.screenshot()
    return pl, reflection, disc


def measure(repeats: int = 15) -> dict:
    from pvenvmap.tools import bench

    pl, reflection, disc = live_plotter({"update": "always", "resolution": 256})
    disc.clear()
    frame, six = [], []
    for _ in range(repeats):
        frame.append(bench._frame(pl))
        six.append(bench._six_bare_faces(pl))
    map_size = reflection.method.remap.target.size[0]
    pl.close()
    return {
        "map_size": map_size,
        "triangles": len(reflection.method.remap.mesh.triangles),
        "disc_ms": 1000 * float(np.median(disc)),
        "frame_ms": 1000 * float(np.median(frame)),
        "six_faces_ms": 1000 * float(np.median(six)),
    }


if __name__ == "__main__":
    print(json.dumps(measure(), indent=None if "--json" in sys.argv else 1))

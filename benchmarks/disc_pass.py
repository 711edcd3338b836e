"""Cost of the stage-2 disc pass (and of one update) in a live frame, A/B across source trees.

python benchmarks/disc_pass.py                 # this tree
python benchmarks/disc_pass.py --compare DIR   # alternate with another checkout, paired

The disc pass is timed inside live frames of the benchmark scene (640x480,
256-px faces), synchronised with ``WaitForCompletion`` on both sides; whole
frames and six bare faces are timed as ``pvenvmap bench`` does.  With
``--compare`` the two trees run in alternating subprocesses, several rounds
each, so drift hits both alike.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np


def measure(repeats: int = 15) -> dict:
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    import warnings

    from pvenvmap import bench
    from pvenvmap.diagnostics import ReflectionAccuracyWarning
    from pvenvmap.measure import new_plotter

    warnings.simplefilter("ignore", ReflectionAccuracyWarning)
    pl = new_plotter(1)
    pl.window_size = [640, 480]
    bench.environment(pl)
    bench._reflector(pl, {"update": "always", "resolution": 256})
    pl.screenshot()
    reflection = next(iter(pl.reflections))
    remap, window = reflection.remap, pl.render_window
    disc: list[float] = []
    render = remap.render

    def timed_render(*args, **kwargs):
        # synchronised on both sides: the faces before it are finished, and
        # so is the pass itself when the clock stops
        window.WaitForCompletion()
        start = time.perf_counter()
        render(*args, **kwargs)
        window.WaitForCompletion()
        disc.append(time.perf_counter() - start)

    remap.render = timed_render
    frame, six = [], []
    for _ in range(repeats):
        frame.append(bench._frame(pl))
        six.append(bench._six_bare_faces(pl))
    remap.render = render
    map_size = remap.target.size[0]
    pl.close()
    return {
        "map_size": map_size,
        "triangles": len(remap.mesh.triangles),
        "disc_ms": 1000 * float(np.median(disc)),
        "frame_ms": 1000 * float(np.median(frame)),
        "six_faces_ms": 1000 * float(np.median(six)),
    }


def _run(tree: Path) -> dict:
    env = {**os.environ, "PYTHONPATH": str(tree)}
    out = subprocess.run(
        [sys.executable, __file__, "--json"], capture_output=True, text=True, env=env, check=True
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def compare(other: Path, rounds: int = 4) -> None:
    here = Path(__file__).resolve().parents[1]
    results: dict[str, list] = {"this": [], "other": []}
    for _ in range(rounds):
        results["this"].append(_run(here))
        results["other"].append(_run(other))
    for name, runs in results.items():
        keys = runs[0].keys()
        print(name, {k: round(float(np.median([r[k] for r in runs])), 2) for k in keys})


if __name__ == "__main__":
    if "--json" in sys.argv:
        print(json.dumps(measure()))
    elif "--compare" in sys.argv:
        compare(Path(sys.argv[sys.argv.index("--compare") + 1]))
    else:
        print(json.dumps(measure(), indent=1))

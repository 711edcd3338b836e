"""What a still, a dragged, a scripted and a spinning-scene frame cost under the default and
each method, over a plain frame (:mod:`pvenvmap.tools.frame_kinds`), on ``pvenvmap demo``'s
scene at 1024x768 with its mirror sphere and with a million-triangle mirror sphere in its place
(the cost of a per-fragment search grows with the fragments a mesh's tiny triangles make).

    python benchmarks/still_frames.py [--rounds N]
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import pvenvmap  # noqa: F401
from pvenvmap.tools.frame_kinds import FRAMES, measure


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=7)
    args = parser.parse_args()
    for resolution, label in ((96, "demo scene"), (1000, "demo scene, 1M-triangle mirror")):
        for frame in FRAMES:
            result = measure(frame, resolution=resolution, rounds=args.rounds)
            ratios = ", ".join(f"{k} {v:.2f}" for k, v in result.items() if k != "plain_ms")
            print(f"{label}, {frame}: plain {result['plain_ms']:.0f} ms; {ratios}", flush=True)


if __name__ == "__main__":
    main()

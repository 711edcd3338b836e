"""The speed/accuracy chart on every scene and method, at the sizes the docs show.

    python benchmarks/true_mirror_chart.py [OUTPUT_DIR]

``pvenvmap chart`` runs every face size from 32 to 1024 in a window as large
as the largest face; this runs 32, 128 and 256 in a 256-px window (a few
minutes on 2 cores) and writes chart_true_mirror.json and .csv (beside the full run's chart.json,
which it leaves alone) and chart_true_mirror.png (in docs/images when the output is docs/data).
"""

from __future__ import annotations

import os
import sys

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

from pathlib import Path

from pvenvmap.tools import chart

if __name__ == "__main__":
    output = Path(sys.argv[1] if len(sys.argv) > 1 else "docs/data")
    images = output.parent / "images" if output.name == "data" else output
    points = chart.run(sizes=(32, 128, 256), window=256, frames=3)
    angular = chart.angular_table(resolution=256, window=256)
    scratch = output / "true_mirror_chart.tmp"
    for _name, path in chart.write(points, angular, scratch).items():
        path = Path(path)
        folder = images if path.suffix == ".png" else output
        target = folder / f"{path.stem}_true_mirror{path.suffix}"
        path.replace(target)
        print(f"wrote {target}")
    scratch.rmdir()

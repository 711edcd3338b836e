"""What ``resolution="auto"`` renders as a reflector grows on screen, and what it costs.

python benchmarks/auto_resolution.py                                # this checkout
python benchmarks/ab.py benchmarks/auto_resolution.py DIR [ROUNDS]  # against another

The benchmark scene (640x480, 250k triangles) with one live reflector
(``update="always"``, resolution and map size automatic), the camera at
distances that put the reflector at about 90, 150, 270 and 400 px across.
Per distance: face and sphere-map size, six bare face renders and the disc
pass (synchronised with ``WaitForCompletion``), medians in ms.
"""

from __future__ import annotations

import json
import math
import sys

import numpy as np

DIAMETERS = (90, 150, 270, 400)


def measure(repeats: int = 9) -> list[dict]:
    from disc_pass import live_plotter  # this folder's: scripts run from here

    from pvenvmap.tools import bench

    pl, reflection, disc = live_plotter({"update": "always"})
    remap = reflection.method.remap
    direction = np.array([7.0, -6.0, 3.5]) / np.linalg.norm([7.0, -6.0, 3.5])
    radius = 1.2  # the reflector sphere's bounding radius about its centroid
    rows = []
    for diameter in DIAMETERS:
        # screen_diameter's formula solved for the distance (30-degree view angle)
        d = math.hypot(480 * radius / (diameter * math.tan(math.radians(15))), radius)
        pl.camera_position = [tuple(d * direction), (0, 0, 0), (0, 0, 1)]
        pl.screenshot()
        disc.clear()
        six = []
        for _ in range(repeats):
            bench._frame(pl)
            six.append(bench._six_bare_faces(pl))
        rows.append(
            {
                "diameter": diameter,
                "face": reflection.face_size,
                "map": remap.target.size[0],
                "six_faces_ms": 1000 * float(np.median(six)),
                "disc_ms": 1000 * float(np.median(disc)),
            }
        )
    pl.close()
    return rows


if __name__ == "__main__":
    rows = measure()
    print(json.dumps(rows) if "--json" in sys.argv else "\n".join(json.dumps(r) for r in rows))

"""Sixteen mirror spheres on a floor (640x480): what the default costs against ``spheremap``.

Issue 17's targets: the first frame of 16 default reflectors <= 2x that of 16 ``spheremap``
ones; a drag's frame <= 2x a plain frame (:mod:`pvenvmap.tools.many_reflectors`).

    python benchmarks/many_reflectors.py
"""

from __future__ import annotations

from pvenvmap.tools.many_reflectors import run


def main() -> None:
    results = {v: run(v) for v in ("default", "spheremap")}
    for variant, r in results.items():
        print(
            f"{variant:<9} first frame {r['first_frame']:.2f} s; over a plain frame: "
            f"idle {r['idle']:.2f}, drag {r['drag']:.2f}, scripted orbit {r['orbit']:.2f}"
        )
    ratio = results["default"]["first_frame"] / results["spheremap"]["first_frame"]
    print(f"first frame, default over spheremap: {ratio:.2f}")


if __name__ == "__main__":
    main()

"""What the default costs on the frames users draw: still, dragged and scripted.

Each variant renders ``pvenvmap demo``'s scene in its own plotter and the frames are
interleaved (drift in the machine's speed hits all alike); the ratios are the medians of
the per-round ratios.  Frames:

- ``still``: nothing changes (a window left open, a notebook re-rendering);
- ``drag``: the camera turns 3 degrees a frame while the window's ``DesiredUpdateRate`` is
  15, as during a mouse drag (:mod:`pvenvmap.interaction`);
- ``orbit``: the same turn at the still rate, as a script draws a movie;
- ``spin``: the camera still and the scene's torus turning 3 degrees a frame about its axis,
  as a script draws a movie of the scene moving beside a still mirror;
- ``recolour``: the camera still and the torus recoloured every frame (gold, orchid), as a
  script draws the scene's colours changing beside a still mirror.

``pvenvmap bench`` reports ``default_still_over_plain``, ``default_drag_over_plain`` and
``default_orbit_over_spheremap`` (the default beside the seed's method);
``benchmarks/still_frames.py`` prints every variant's, and each over ``plain_culled``: the
plain scene with its sphere's back faces culled (``culling="back"``), as every reflection
method culls a closed mirror's (:mod:`pvenvmap.render.face_culling`) and a plain actor does
only when asked.
"""

from __future__ import annotations

import numpy as np

from .measure import frame_seconds

VARIANTS = {
    "plain": False,
    "plain_culled": None,
    "default": True,
    "spheremap": {"method": "spheremap"},
    "cubemap": {"method": "cubemap"},
    "localized": {"method": "localized"},
}
FRAMES = ("still", "drag", "orbit", "spin", "recolour")
SPINNER_CENTRE = (-3.0, -3.0, 0.0)
"""Where :func:`~pvenvmap.tools.scenes.add_demo_scene` puts the torus ``spin`` turns and
``recolour`` recolours."""


def _plotter(options, *, window, resolution: int):
    import pyvista as pv

    from .scenes import add_demo_scene

    pl = pv.Plotter(off_screen=True, window_size=list(window))
    mirror = pv.Sphere(radius=1.2, theta_resolution=resolution, phi_resolution=resolution // 2)
    if options is True:
        add_demo_scene(pl, mesh=mirror)
    elif options is False or options is None:
        actor = add_demo_scene(pl, mesh=mirror, method="spheremap")
        pl.reflections.remove(actor)
        if options is None:
            actor.prop.culling = "back"
    else:
        add_demo_scene(pl, mesh=mirror, method=options["method"])
    # close enough that the mirror fills about a fifth of the window
    pl.camera_position = [(3.0, -3.6, 1.6), (0.0, 0.0, -0.2), (0.0, 0.0, 1.0)]
    pl.screenshot()
    pl.render()
    return pl


def _spinner(pl):
    """The demo scene's torus, set to turn about its own axis (``spin``) or recoloured."""
    actor = next(
        a for a in pl.renderer.actors.values() if np.allclose(a.center, SPINNER_CENTRE, atol=0.2)
    )
    actor.origin = SPINNER_CENTRE
    return actor


def measure(
    frame: str,
    *,
    window=(1024, 768),
    resolution: int = 96,
    rounds: int = 7,
    variants=tuple(VARIANTS),
) -> dict:
    """Median per-round ratios of each variant's ``frame`` over the plain one's.

    Returns
    -------
    dict
        ``plain_ms``, ``{variant}_over_plain`` for each variant and, with both,
        ``default_over_spheremap``.
    """
    if frame not in FRAMES:
        raise ValueError(f"frame must be one of {FRAMES}, got {frame!r}")
    names = ["plain", *(v for v in variants if v != "plain")]
    plotters = {n: _plotter(VARIANTS[n], window=window, resolution=resolution) for n in names}
    if frame == "drag":
        for pl in plotters.values():
            pl.render_window.SetDesiredUpdateRate(15.0)
    moving = frame in ("spin", "recolour")
    spinners = {name: _spinner(pl) for name, pl in plotters.items()} if moving else {}
    times = {name: [] for name in plotters}
    try:
        for _ in range(rounds):
            for name, pl in plotters.items():
                if frame == "spin":
                    spinners[name].rotate_z(3.0)
                elif frame == "recolour":
                    prop = spinners[name].prop
                    prop.color = "orchid" if prop.color == "gold" else "gold"
                elif frame != "still":
                    pl.camera.azimuth += 3.0
                times[name].append(frame_seconds(pl))
    finally:
        for pl in plotters.values():
            pl.close()
    t = {k: np.asarray(v) for k, v in times.items()}
    out = {"plain_ms": float(np.median(t["plain"]) * 1000)}
    for name in names[1:]:
        out[f"{name}_over_plain"] = float(np.median(t[name] / t["plain"]))
    if "default" in t and "spheremap" in t:
        out["default_over_spheremap"] = float(np.median(t["default"] / t["spheremap"]))
    if "plain_culled" in t:
        for name in names[1:]:
            if name != "plain_culled":
                out[f"{name}_over_plain_culled"] = float(np.median(t[name] / t["plain_culled"]))
    return out


def default_ratios(*, window=(1024, 768), rounds: int = 7) -> dict:
    """The default's three headline ratios (``pvenvmap bench``)."""
    still = measure("still", window=window, rounds=rounds, variants=("default",))
    drag = measure("drag", window=window, rounds=rounds, variants=("default",))
    orbit = measure("orbit", window=window, rounds=rounds, variants=("default", "spheremap"))
    return {
        "default_still_over_plain": still["default_over_plain"],
        "default_drag_over_plain": drag["default_over_plain"],
        "default_orbit_over_spheremap": orbit["default_over_spheremap"],
    }

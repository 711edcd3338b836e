"""Measure one configuration: frame time and error against the ray-traced truth.

Shared by ``pvenvmap chart``, the failure-regime study and the tests.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING

import numpy as np
from scipy import ndimage

from ..diagnostics import quiet_accuracy_warnings
from ..geometry import spheremap
from ..render import actor_data
from ..truth import metrics, reference

if TYPE_CHECKING:
    from collections.abc import Sequence

    import pyvista as pv
    from numpy.typing import ArrayLike


@dataclass
class Measurement:
    """One point of the chart.

    ``mean_error``/``psnr``/``wrong_fraction`` compare with the true mirror
    (ray traced from the surface); the ``*_centroid`` ones with what an ideal
    environment map shows (traced from the centroid): the method's own error.
    """

    scene: str
    method: str
    resolution: int
    frame_ms: float
    plain_ms: float
    pixels: int
    mean_error: float
    psnr: float
    wrong_fraction: float
    mean_error_centroid: float
    psnr_centroid: float
    angular_p95: float = float("nan")
    angular_p99: float = float("nan")
    roughness: float = 0.0

    @property
    def added_ms(self) -> float:
        """Reflective frame minus plain frame.

        Negative where the update is cheaper than the lighting a perfect
        mirror skips (the plain frame lights the same surface).
        """
        return self.frame_ms - self.plain_ms

    def as_dict(self) -> dict:
        """Plain values (JSON/CSV ready)."""
        return asdict(self)


def in_fresh_process(code: str, *args: str):
    """Run Python ``code`` (with ``args`` as ``sys.argv[1:]``) in a new process, with its own
    imports, GL context and shader compiles, and return the JSON value its last line of
    output holds."""
    out = subprocess.run(
        [sys.executable, "-c", code, *args],
        capture_output=True,
        text=True,
        check=True,
        env={**os.environ, "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow"},
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def in_turn(variants: Sequence, round_index: int) -> Sequence:
    """``variants`` in the order round ``round_index`` of a paired measurement runs them:
    reversed every other round, as the first of two fresh processes runs about 5 % slower,
    whichever code it runs (a plain cold start, 12 pairs each way: 1.054 and 0.982).

    Examples
    --------
    >>> from pvenvmap.tools.measure import in_turn
    >>> in_turn(("plain", "default"), 0), in_turn(("plain", "default"), 1)
    (('plain', 'default'), ('default', 'plain'))
    """
    return variants if round_index % 2 == 0 else variants[::-1]


def new_plotter(window: int):
    """An off-screen square plotter."""
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    import pyvista as pv

    import pvenvmap  # noqa: F401

    return pv.Plotter(off_screen=True, window_size=(window, window))


def frame_seconds(plotter: pv.Plotter) -> float:
    """Seconds to render one frame and wait for the GL to finish it."""
    start = time.perf_counter()
    plotter.render()
    plotter.render_window.WaitForCompletion()
    return time.perf_counter() - start


def timed_frames(plotter: pv.Plotter, frames: int) -> float:
    """Median milliseconds of ``frames`` rendered and finished frames."""
    return 1000.0 * float(np.median([frame_seconds(plotter) for _ in range(frames)]))


def reflector_pixels(truth: reference.Truth) -> np.ndarray:
    """Reflector pixels away from the silhouette (antialiasing edges)."""
    return ndimage.binary_erosion(truth.reflector, iterations=1)


def error_against_truth(
    image: ArrayLike, plotter: pv.Plotter, *, mode: str
) -> tuple[dict, reference.Truth]:
    """Metrics of a rendered image over the reflector pixels."""
    composite, view = actor_data.camera_matrices(plotter.renderer)
    height, width = image.shape[:2]
    scene = reference.scene_from_plotter(plotter)
    truth = reference.render_truth(scene, composite, view, width, height, mode=mode)
    mask = reflector_pixels(truth)
    angles = spheremap.reflection_angle_degrees(truth.reflection_eye[mask])
    return metrics.summarize(image[mask], truth.image[mask], angles), truth


DRAG_RATE = 15.0
"""The ``DesiredUpdateRate`` a mouse drag sets (VTK's interactor default)."""


@quiet_accuracy_warnings()
def measure(
    add_scene,
    *,
    scene: str,
    method: str,
    resolution: int,
    window: int,
    frames: int = 5,
    roughness: float = 0.0,
    interactive: bool = False,
) -> Measurement:
    """Frame time and error of one method at one face size on one scene.

    A plain plotter (the same scene, reflectors drawn as ordinary actors) is
    rendered in alternation with the reflective one, so that ``frame_ms``
    and ``plain_ms`` are measured under the same load.

    Parameters
    ----------
    add_scene : callable
        ``add_scene(plotter, options) -> list of reflector actors``; options
        ``False`` must give the plain scene.
    scene, method : str
    resolution : int
        Face size.
    window : int
        Square window edge (>= ``resolution``).
    frames : int
        Timed frames of each (median), after one warm-up.
    roughness : float, default: 0.0
        Recorded with the point: the reflectors' PBR roughness ``add_scene`` gave them
        (the truth follows their material).
    interactive : bool, default: False
        Frames of a mouse drag instead (:mod:`pvenvmap.interaction`): the window's
        ``DesiredUpdateRate`` at 15, the camera turning half a degree a frame in both
        plotters, ``update="auto"``; the error is the last interactive frame's, against the
        truth at its camera.  The point's method is ``"<method> (interactive)"``.
    """
    options = {"method": method, "resolution": resolution, "update": "always"}
    if interactive:
        options = {"method": method, "resolution": resolution}
    live, plain = new_plotter(window), new_plotter(window)
    try:
        add_scene(live, options)
        add_scene(plain, False)
        live.screenshot()  # first frames: shaders, buffers
        plain.screenshot()
        live_samples, plain_samples = [], []
        if interactive:
            live.render_window.SetDesiredUpdateRate(DRAG_RATE)
        for _ in range(frames):
            if interactive:
                for pl in (live, plain):
                    pl.camera.Azimuth(0.5)
            live_samples.append(timed_frames(live, 1))
            plain_samples.append(timed_frames(plain, 1))
        image = live.screenshot() / 255.0
        surface, _ = error_against_truth(image, live, mode="surface")
        centroid, _ = error_against_truth(image, live, mode="centroid")
    finally:
        live.close()
        plain.close()
    return Measurement(
        scene=scene,
        method=f"{method} (interactive)" if interactive else method,
        resolution=resolution,
        frame_ms=float(np.median(live_samples)),
        plain_ms=float(np.median(plain_samples)),
        pixels=surface["pixels"],
        mean_error=surface["mean_error"],
        psnr=surface["psnr"],
        wrong_fraction=surface["wrong_fraction"],
        mean_error_centroid=centroid["mean_error"],
        psnr_centroid=centroid["psnr"],
        roughness=float(roughness),
    )


@quiet_accuracy_warnings()
def angular_errors(*, method: str, resolution: int, window: int, camera=None) -> dict:
    """Angular error of the looked-up direction, per band, in a direction-encoded sky.

    Two renders of the same view (a coarse and a fine code,
    :mod:`pvenvmap.truth.direction_sky`) resolve the direction each reflector pixel
    shows to about 0.06 degrees.

    Returns
    -------
    dict
        :func:`pvenvmap.truth.metrics.summarize` output with the ``angular_*``
        entries, plus ``quantization_p99``: the same statistic for the exact
        truth rounded to 8 bits in both codes, the floor of the measurement.
    """
    import pyvista as pv

    from ..truth.direction_sky import (
        WAVE_PERIODS,
        add_direction_sky,
        decode_two_pass,
        triangle_wave,
    )

    camera = camera or [(0.6, -4.2, 1.6), (0, 0, 0), (0, 0, 1)]
    images = {}
    for code in ("coarse", "fine"):
        plotter = new_plotter(window)
        try:
            add_direction_sky(plotter, code=code)
            plotter.add_mesh(
                pv.Sphere(radius=1.0, theta_resolution=128, phi_resolution=128),
                dynamic_reflection={"method": method, "resolution": resolution},
            )
            plotter.camera_position = camera
            images[code] = plotter.screenshot() / 255.0
            composite, view = actor_data.camera_matrices(plotter.renderer)
            truth = reference.render_truth(
                reference.scene_from_plotter(plotter),
                composite,
                view,
                window,
                window,
                mode="centroid",
            )
        finally:
            plotter.close()
    mask = reflector_pixels(truth)
    expected = truth.reflection_eye[mask] @ view[:3, :3]
    looked_up = decode_two_pass(images["coarse"][mask], images["fine"][mask])
    angular = metrics.angular_error_degrees(looked_up, expected)
    angles = spheremap.reflection_angle_degrees(truth.reflection_eye[mask])
    exact = 0.5 + 0.5 * expected
    out = metrics.summarize(images["coarse"][mask], exact, angles, angular=angular)
    floor = decode_two_pass(
        np.round(exact * 255) / 255, np.round(triangle_wave(WAVE_PERIODS * exact) * 255) / 255
    )
    out["quantization_p99"] = float(
        np.percentile(metrics.angular_error_degrees(floor, expected), 99)
    )
    return out

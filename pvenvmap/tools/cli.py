"""Command line: ``pvenvmap demo``."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path


def _has_display() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")) or sys.platform in (
        "win32",
        "darwin",
    )


def render_demo(
    *,
    output: str = "pvenvmap-demo.png",
    gif: str | None = None,
    method: str = "auto",
    mesh: str | None = None,
    window_size=(800, 600),
    frames: int = 36,
    show: bool = False,
    orbit_for: float | None = None,
) -> None:
    """Render the built-in scene: a mirror sphere among coloured objects.

    Parameters
    ----------
    output : str
        PNG written from the first view.
    gif : str, optional
        Also write an orbit of ``frames`` frames as a GIF.
    method : str
        ``"auto"`` or a :data:`pvenvmap.methods.ENVIRONMENT_METHODS` entry.
    mesh : str, optional
        A mesh file to use as the mirror instead of the sphere
        (:func:`pvenvmap.tools.scenes.read_mesh`).
    window_size : (2,) int
    frames : int
    show : bool
        Open an interactive window afterwards.
    orbit_for : float, optional
        In that window, orbit the camera for this many seconds by dragging
        it with the mouse (the interactor's own events, as a user's), print
        how many times the reflection was captured, and close the window.
    """
    if not show:  # headless: EGL, without VTK's "bad X server connection" warning first
        os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    import pyvista as pv

    import pvenvmap  # noqa: F401
    from pvenvmap.tools.scenes import add_demo_scene, fitted, read_mesh

    reflector = None if mesh is None else fitted(read_mesh(mesh), 2.4)
    pl = pv.Plotter(off_screen=True, window_size=list(window_size))
    add_demo_scene(pl, method=method, mesh=reflector)
    pl.camera_position = [(7.5, -6.0, 4.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
    pl.screenshot(output)
    print(f"wrote {output}")
    if gif:
        pl.open_gif(gif)
        for _ in range(frames):
            pl.camera.azimuth += 360.0 / frames
            pl.write_frame()
        print(f"wrote {gif}")
    pl.close()
    if show:
        pl = pv.Plotter(window_size=list(window_size))
        mirror = add_demo_scene(pl, method=method, mesh=reflector)
        pl.camera_position = [(7.5, -6.0, 4.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
        if orbit_for:
            _drag_the_camera(pl, mirror, steps=max(int(10 * orbit_for), 1))
        pl.show()


def _drag_the_camera(pl, mirror, *, steps: int) -> None:
    """Every 100 ms, a left-button drag through the window's own interactor; then close."""

    def drag(step: int) -> None:
        interactor = pl.iren.interactor
        x, y = (v // 2 for v in pl.window_size)
        interactor.SetEventPosition(x, y)
        interactor.InvokeEvent("LeftButtonPressEvent")
        interactor.SetEventPosition(x + 12, y)
        interactor.InvokeEvent("MouseMoveEvent")
        interactor.InvokeEvent("LeftButtonReleaseEvent")
        if step + 1 >= steps:
            print(f"orbited: the reflection was captured {pl.reflections[mirror].captures} times")
            interactor.TerminateApp()

    pl.add_timer_event(max_steps=steps, duration=100, callback=drag)


def window_size(text: str) -> tuple[int, int]:
    """Parse ``WIDTHxHEIGHT`` (``argparse`` type): two whole numbers from 16 to 8192."""
    parts = text.lower().split("x")
    try:
        width, height = (int(v) for v in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected WIDTHxHEIGHT such as 640x480, got {text!r}"
        ) from None
    if not (16 <= width <= 8192 and 16 <= height <= 8192):
        raise argparse.ArgumentTypeError(f"width and height must be 16 to 8192, got {text!r}")
    return width, height


def writable_dir(path: str) -> str:
    """Check, before minutes of measuring, that ``path`` is or can become a folder."""
    try:
        Path(path).mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise argparse.ArgumentTypeError(f"{path!r}: {error.strerror}") from None
    if not os.access(path, os.W_OK):
        raise argparse.ArgumentTypeError(f"{path!r}: cannot write there")
    return path


def readable_file(path: str) -> str:
    """An existing file (``argparse`` type)."""
    if not Path(path).is_file():
        raise argparse.ArgumentTypeError(f"no file at {path!r}")
    return path


def writable_file(path: str) -> str:
    """Check that a file can be written at ``path``: its folder exists and takes a new file.

    Tried, not judged from permission bits: root may "write" in ``/proc`` and still fail.
    """
    target = Path(path)
    if target.is_dir():
        raise argparse.ArgumentTypeError(f"{path!r} is a folder, not a file")
    folder = target.parent
    if not folder.is_dir():
        raise argparse.ArgumentTypeError(f"{path!r}: no writable folder {str(folder)!r}")
    existed = target.exists()
    try:
        with open(target, "ab"):
            pass
    except OSError as error:
        raise argparse.ArgumentTypeError(
            f"{path!r}: no writable folder {str(folder)!r} ({error.strerror})"
        ) from None
    if not existed:
        target.unlink()
    return path


def image_file(path: str) -> str:
    """A writable file whose suffix names an image format ``Plotter.screenshot`` writes."""
    from pyvista.plotting.plotter import SUPPORTED_FORMATS

    if Path(path).suffix.lower() not in SUPPORTED_FORMATS:
        raise argparse.ArgumentTypeError(
            f"{path!r}: not an image file name; use one of {', '.join(SUPPORTED_FORMATS)}"
        )
    return writable_file(path)


def gif_file(path: str) -> str:
    """A writable file ending in ``.gif``."""
    if Path(path).suffix.lower() != ".gif":
        raise argparse.ArgumentTypeError(f"{path!r}: a GIF's name ends in .gif")
    return writable_file(path)


def main(argv=None) -> int:
    """Entry point of the ``pvenvmap`` command."""
    from pvenvmap import __version__
    from pvenvmap.methods import ENVIRONMENT_METHODS as METHODS

    parser = argparse.ArgumentParser(prog="pvenvmap", description=__doc__)
    parser.add_argument("--version", action="version", version=f"pvenvmap {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser(
        "demo", help="render the built-in scene to an image (and a window if there is a display)"
    )
    demo.add_argument(
        "--output",
        default="pvenvmap-demo.png",
        type=image_file,
        help="image to write (.png, .jpg, .bmp or .tif)",
    )
    demo.add_argument("--gif", default=None, type=gif_file, help="also write an orbit GIF here")
    demo.add_argument("--method", default="auto", choices=("auto", *METHODS))
    demo.add_argument(
        "--mesh", default=None, type=readable_file, help="a mesh file to use as the mirror"
    )
    demo.add_argument("--no-window", action="store_true", help="never open a window")
    demo.add_argument(
        "--orbit-for",
        type=float,
        default=None,
        metavar="SECONDS",
        help="in the window, drag the camera around for SECONDS, then close it",
    )
    chart = sub.add_parser(
        "chart", help="error against frame time for every method (PNG, CSV, JSON)"
    )
    chart.add_argument("--quick", action="store_true", help="a CI-sized run")
    chart.add_argument(
        "--output-dir",
        default="chart",
        type=writable_dir,
        help="where to write chart.png/.csv/.json",
    )
    chart.add_argument("--replot", default=None, help="redraw from a saved chart.json")
    bench = sub.add_parser("bench", help="frame-cost ratios (table, JSON, PNG)")
    bench.add_argument("--quick", action="store_true", help="a CI-sized run")
    bench.add_argument("--output-dir", default="bench", type=writable_dir)
    bench.add_argument(
        "--window",
        default=None,
        type=window_size,
        help="WIDTHxHEIGHT of the main window (default 640x480, 320x240 with --quick)",
    )
    args = parser.parse_args(argv)
    if args.command == "bench":
        from pvenvmap.tools.bench import main as bench_main

        window = args.window or ((320, 240) if args.quick else (640, 480))
        return bench_main(quick=args.quick, output_dir=args.output_dir, window=window)
    if args.command == "chart":
        from pvenvmap.tools.chart import load
        from pvenvmap.tools.chart import main as chart_main

        if args.replot:
            try:
                load(args.replot)
            except (OSError, ValueError, KeyError, TypeError) as error:
                parser.error(f"--replot {args.replot!r} is not a readable chart.json: {error}")
        return chart_main(quick=args.quick, output_dir=args.output_dir, replot=args.replot)
    if args.command == "demo":
        render_demo(
            output=args.output,
            gif=args.gif,
            method=args.method,
            mesh=args.mesh,
            show=_has_display() and not args.no_window,
            orbit_for=args.orbit_for,
        )
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())

"""pvenvmap: live mirror reflections for PyVista and VTK meshes.

``import pvenvmap`` makes ``Plotter.add_mesh`` accept ``dynamic_reflection``:

>>> import pyvista as pv
>>> import pvenvmap
>>> pl = pv.Plotter(off_screen=True)
>>> _ = pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
>>> _ = pl.add_mesh(pv.Sphere(), dynamic_reflection=True)
>>> image = pl.screenshot()
>>> pl.close()

The package's parts: :mod:`pvenvmap.geometry` (pure numpy: cube faces,
sphere-map coordinates, the disc mesh, sizing), :mod:`pvenvmap.render`
(VTK/OpenGL plumbing), :mod:`pvenvmap.methods` (one class per reflection
method, registered by name), :mod:`pvenvmap.truth` (the ray-traced reference
and the error metrics) and :mod:`pvenvmap.tools` (benchmark, chart, command
line, built-in scenes).
"""

from __future__ import annotations

from .diagnostics import ClientSideRenderingWarning, ReflectionAccuracyWarning
from .methods import METHODS
from .options import ReflectionOptions, parse_options
from .plotter import Reflections, disable, enable
from .reflector import DynamicReflection

__version__ = "0.1.0"

enable()

__all__ = [
    "METHODS",
    "ClientSideRenderingWarning",
    "DynamicReflection",
    "ReflectionAccuracyWarning",
    "ReflectionOptions",
    "Reflections",
    "disable",
    "enable",
    "parse_options",
]

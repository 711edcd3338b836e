"""pvenvmap: live mirror reflections for PyVista and VTK meshes.

``import pvenvmap`` makes ``Plotter.add_mesh`` accept ``dynamic_reflection``:

>>> import pyvista as pv
>>> import pvenvmap
>>> pl = pv.Plotter(off_screen=True)
>>> _ = pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
>>> _ = pl.add_mesh(pv.Sphere(), dynamic_reflection=True)
>>> image = pl.screenshot()
>>> pl.close()
"""

from __future__ import annotations

from .diagnostics import ReflectionAccuracyWarning
from .options import METHODS, ReflectionOptions, parse_options
from .plotter import Reflections, disable, enable
from .reflector import DynamicReflection

__version__ = "0.1.0"

enable()

__all__ = [
    "METHODS",
    "DynamicReflection",
    "ReflectionAccuracyWarning",
    "ReflectionOptions",
    "Reflections",
    "disable",
    "enable",
    "parse_options",
]

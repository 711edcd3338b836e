"""The reflection methods, one class per module, registered by name.

======================== ==========================================================
``spheremap``            the seed's three stages, looked up per fragment
``spheremap_vertex``     the seed's per-vertex texgen
``cubemap``              the six faces looked up per fragment; view-independent
``pbr_static``           the baseline: VTK's PBR environment, captured once
``planar``               an exact mirror for a flat reflector: the mirrored view
``localized``            a distance-corrected cube map: near objects in the right place
======================== ==========================================================

A new method is a :class:`Method` subclass in its own module, registered
with :func:`register`; nothing else changes.

Examples
--------
>>> from pvenvmap import methods
>>> methods.get("cubemap").view_dependent
False
>>> methods.METHODS
('spheremap', 'spheremap_vertex', 'cubemap', 'pbr_static', 'planar', 'localized')
"""

from __future__ import annotations

# Importing a method's module registers it; the order is the order of METHODS.
# isort: off
from . import spheremap
from . import spheremap_vertex
from . import cubemap
from . import pbr_static
from . import planar
from . import localized

# isort: on
from .base import CaptureJob, Method
from .registry import get, names, register, unregister

METHODS = names()
"""The methods pvenvmap ships; the first is the default."""

ENVIRONMENT_METHODS = tuple(name for name in METHODS if not get(name).flat_only)
"""The methods that draw any reflector (environment maps captured at its centre)."""

__all__ = [
    "ENVIRONMENT_METHODS",
    "METHODS",
    "CaptureJob",
    "Method",
    "cubemap",
    "get",
    "localized",
    "names",
    "pbr_static",
    "planar",
    "register",
    "spheremap",
    "spheremap_vertex",
    "unregister",
]

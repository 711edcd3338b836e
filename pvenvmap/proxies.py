"""Model no more than a face can show: decimated proxies and skipped specks.

A face ``N`` pixels across cannot show more than about one triangle per
pixel an actor covers.  :func:`face_pixels_across` estimates an actor's
extent in a face from its bounding sphere; :class:`ProxyCache` swaps actors
that carry far more triangles than that for quadric-clustered proxies
(cached per actor, rebuilt when its data or the needed detail changes) and
drops actors under a pixel.
"""

from __future__ import annotations

import math

import numpy as np

from . import _vtk as vtk

MIN_TRIANGLES_FOR_PROXY = 20_000
"""Smaller actors are always drawn as they are."""

TRIANGLES_PER_PIXEL = 4.0
"""An actor is proxied when it has more triangles than this per covered pixel."""


def face_pixels_across(centroid, bounds, face_size: int) -> float:
    """Approximate extent (pixels) of a bounded actor in a 90-degree face.

    Returns ``inf`` when the capture point is inside the actor's bounding
    sphere (it may fill every face).
    """
    b = np.asarray(bounds, dtype=float)
    center = 0.5 * (b[0::2] + b[1::2])
    radius = 0.5 * float(np.linalg.norm(b[1::2] - b[0::2]))
    distance = float(np.linalg.norm(center - np.asarray(centroid, dtype=float)))
    if distance <= radius:
        return math.inf
    angle = 2.0 * math.asin(radius / distance)
    return angle / (math.pi / 2.0) * face_size


def _triangles(data) -> int:
    return int(data.GetNumberOfCells()) if data is not None else 0


def _proxyable(actor) -> bool:
    """Solid-coloured or cell-coloured, untextured polygonal actors only.

    Clustering replaces the points, so point scalars and texture
    coordinates would be lost; such actors are drawn at full detail.
    """
    if not actor.IsA("vtkActor") or actor.GetTexture() is not None:
        return False
    mapper = actor.GetMapper()
    data = mapper.GetInput() if mapper is not None else None
    if not isinstance(data, vtk.vtkPolyData):
        return False
    if mapper.GetScalarVisibility() and data.GetPointData().GetScalars() is not None:
        return mapper.GetScalarMode() in (
            vtk.VTK_SCALAR_MODE_USE_CELL_DATA,
            vtk.VTK_SCALAR_MODE_USE_CELL_FIELD_DATA,
        )
    return True


class ProxyCache:
    """Proxies of heavy actors, keyed by actor, data time and detail."""

    def __init__(self) -> None:
        self._entries: dict[int, tuple] = {}
        self.built = 0

    def select(self, props, centroid, face_size: int) -> list:
        """What to draw in the faces instead of ``props``."""
        out = []
        for prop in props:
            across = face_pixels_across(centroid, prop.GetBounds(), face_size)
            if across < 1.0:
                continue  # under a pixel of any face
            out.append(self._maybe_proxy(prop, across, face_size))
        return out

    def _maybe_proxy(self, actor, across: float, face_size: int):
        if not _proxyable(actor):
            return actor
        data = actor.GetMapper().GetInput()
        triangles = _triangles(data)
        pixels = min(across, face_size) ** 2
        if triangles < MIN_TRIANGLES_FOR_PROXY or triangles < TRIANGLES_PER_PIXEL * pixels:
            return actor
        # One clustering cell per two face pixels across the actor's bounding
        # sphere (which overstates its extent), rounded up to a power of two
        # so that small camera moves reuse the proxy.
        cells = max(min(across, face_size) / 2.0, 8.0)
        divisions = int(min(2 ** math.ceil(math.log2(cells)), 512))
        key = (data.GetMTime(), actor.GetMapper().GetMTime(), divisions)
        entry = self._entries.get(id(actor))
        if entry is None or entry[0] != key:
            entry = (key, self._build(actor, divisions))
            self._entries[id(actor)] = entry
            self.built += 1
        proxy = entry[1]
        proxy.SetUserMatrix(actor.GetMatrix())
        proxy.SetVisibility(actor.GetVisibility())
        return proxy

    @staticmethod
    def _build(actor, divisions: int):
        source = actor.GetMapper()
        cluster = vtk.vtkQuadricClustering()
        cluster.SetInputData(source.GetInput())
        cluster.SetNumberOfDivisions(divisions, divisions, divisions)
        cluster.AutoAdjustNumberOfDivisionsOff()
        cluster.CopyCellDataOn()
        cluster.Update()
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputData(cluster.GetOutput())
        mapper.SetScalarVisibility(source.GetScalarVisibility())
        mapper.SetScalarMode(source.GetScalarMode())
        mapper.SetColorMode(source.GetColorMode())
        mapper.SetLookupTable(source.GetLookupTable())
        mapper.SetScalarRange(source.GetScalarRange())
        mapper.SetUseLookupTableScalarRange(source.GetUseLookupTableScalarRange())
        mapper.SetArrayName(source.GetArrayName())
        mapper.SetArrayAccessMode(source.GetArrayAccessMode())
        mapper.SetArrayComponent(source.GetArrayComponent())
        mapper.SetInterpolateScalarsBeforeMapping(source.GetInterpolateScalarsBeforeMapping())
        proxy = vtk.vtkActor()
        proxy.SetMapper(mapper)
        proxy.SetProperty(actor.GetProperty())
        return proxy

    def clear(self) -> None:
        """Drop every proxy."""
        self._entries.clear()

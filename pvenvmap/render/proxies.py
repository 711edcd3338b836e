"""Model no more than a face can show: decimated proxies and skipped specks.

A face ``N`` pixels across cannot show more than about one triangle per
pixel an actor covers.  :func:`pvenvmap.geometry.sizing.face_pixels_across`
estimates an actor's extent in a face from its bounding sphere; :class:`ProxyCache` swaps actors
that carry far more triangles than that for quadric-clustered proxies
(cached per actor, rebuilt when its data or the needed detail changes) and
drops actors under a pixel.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..geometry.sizing import face_pixels_across, proxy_divisions
from . import vtk_classes as vtk

if TYPE_CHECKING:
    from collections.abc import Sequence

    from numpy.typing import ArrayLike
    from vtkmodules.vtkCommonDataModel import vtkDataSet
    from vtkmodules.vtkRenderingCore import vtkActor, vtkProp3D


MIN_TRIANGLES_FOR_PROXY = 20_000
"""Smaller actors are always drawn as they are."""

TRIANGLES_PER_PIXEL = 4.0
"""An actor is proxied when it has more triangles than this per covered pixel."""


def _triangles(data: vtkDataSet) -> int:
    return int(data.GetNumberOfCells()) if data is not None else 0


def _proxyable(actor: vtkActor) -> bool:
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

    def select(self, props: Sequence[vtkProp3D], centroid: ArrayLike, face_size: int) -> list:
        """What to draw in the faces instead of ``props``."""
        out = []
        for prop in props:
            across = face_pixels_across(centroid, prop.GetBounds(), face_size)
            if across < 1.0:
                continue  # under a pixel of any face
            out.append(self._maybe_proxy(prop, across, face_size))
        return out

    def _maybe_proxy(self, actor: vtkActor, across: float, face_size: int):
        if not _proxyable(actor):
            return actor
        data = actor.GetMapper().GetInput()
        triangles = _triangles(data)
        pixels = min(across, face_size) ** 2
        if triangles < MIN_TRIANGLES_FOR_PROXY or triangles < TRIANGLES_PER_PIXEL * pixels:
            return actor
        divisions = proxy_divisions(across, face_size)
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
    def _build(actor: vtkActor, divisions: int):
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

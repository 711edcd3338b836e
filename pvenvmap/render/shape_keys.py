"""What of a prop its depths show, as keys: its data's shape, and what it draws of it.

What is kept of a capture's depths (``localized``'s layers behind near objects, the
screen cache's hits) and of a prop's world-space geometry (surface distances) keys on
these, not on a prop's colours: a recapture for colours alone keeps them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from vtkmodules.vtkCommonCore import vtkObject

from . import actor_data

if TYPE_CHECKING:
    from vtkmodules.vtkRenderingCore import vtkProp3D


_STAMPS: dict[str, tuple] = {}
"""By data address: (its MTime, its polygons' index arrays' times, its stamp)."""


def geometry_stamp(data) -> tuple | int | None:
    """What of a data set its shape is, as a key: for polygon data its own modification
    time, its points, point normals, ghost markings and cells (each object and its time: a
    cell array's own time does not follow its arrays'), not its other point and cell data
    (colours); for other kinds its whole MTime.

    Kept while the data's MTime and its polygons' index arrays' times hold (sixteen mirrors
    read about 800 stamps on their first frame: 0.13 s made afresh each time).
    """
    if data is None:
        return None
    if not data.IsA("vtkPolyData"):
        return data.GetMTime()
    polys = data.GetPolys()
    check = (
        data.GetMTime(),
        polys.GetConnectivityArray().GetMTime(),
        polys.GetOffsetsArray().GetMTime(),
    )
    address = data.__this__
    kept = _STAMPS.get(address)
    if kept is not None and kept[0] == check:
        return kept[1]
    # Called through the class, VTK's wrapper calls vtkObject's own GetMTime, which leaves
    # out the point and cell data: points edited as raw arrays then ``data.Modified()``
    # (VTK's idiom) are seen, scalars set are not.
    parts = [
        data.GetPoints(),
        data.GetPointData().GetNormals(),
        data.GetPointData().GetArray("vtkGhostType"),
        data.GetCellData().GetArray("vtkGhostType"),
    ]
    for cells in (data.GetVerts(), data.GetLines(), data.GetPolys(), data.GetStrips()):
        parts += [cells, cells.GetOffsetsArray(), cells.GetConnectivityArray()]
    stamps = tuple((actor_data.address(p), p.GetMTime()) if p is not None else None for p in parts)
    stamp = (vtkObject.GetMTime(data), *stamps)
    if len(_STAMPS) > 4096:
        _STAMPS.clear()  # addresses of data sets long gone (a new one has a newer MTime)
    _STAMPS[address] = (check, stamp)
    return stamp


def depth_key(prop: vtkProp3D) -> tuple:
    """What of a prop a capture's depths show, as a key: its
    :func:`~pvenvmap.render.actor_data.redraw_key` less what colours it alone (its colour,
    lighting and scalars' colours).

    For an actor drawn by a polygon mapper whose data is a ``vtkPolyData``: which prop, its
    visibility and placement, what its property draws of it (representation, point and line
    sizes, spheres and tubes, edges, culling, whether it is opaque), its texture, mapper,
    clipping planes, and its data's shape (:func:`geometry_stamp`); not its shader property,
    as the redraw key (a reflector swaps its own programs).  Other props, and the data of
    other kinds, key as they redraw (colours included).
    """
    mapper = prop.GetMapper() if prop.IsA("vtkActor") else None
    polygons = mapper is not None and (
        mapper.IsA("vtkDataSetMapper")
        or (mapper.IsA("vtkPolyDataMapper") and not mapper.IsA("vtkCompositePolyDataMapper"))
    )
    if not polygons:
        return actor_data.redraw_key(prop)
    prop.GetRedrawMTime()  # brings the mapper's input up to date, as redraw_key does
    data = actor_data.current_input(prop)
    if data is None or not data.IsA("vtkPolyData"):
        return actor_data.redraw_key(prop)
    p = prop.GetProperty()
    table = mapper.GetLookupTable()
    planes = mapper.GetClippingPlanes()
    texture = prop.GetTexture()
    return (
        *actor_data.placement_key(prop),
        (
            p.GetRepresentation(),
            p.GetPointSize(),
            p.GetLineWidth(),
            p.GetRenderPointsAsSpheres(),
            p.GetRenderLinesAsTubes(),
            p.GetEdgeVisibility(),
            p.GetBackfaceCulling(),
            p.GetFrontfaceCulling(),
            p.GetOpacity() >= 1.0,  # a translucent prop leaves no depth
        ),
        # a table with translucent colours makes the prop translucent
        bool(mapper.GetScalarVisibility() and table is not None and not table.IsOpaque()),
        (actor_data.address(texture), texture.GetMTime()) if texture is not None else None,
        actor_data.address(mapper),
        None
        if planes is None
        else tuple(
            (actor_data.address(planes.GetItemAsObject(i)), planes.GetItemAsObject(i).GetMTime())
            for i in range(planes.GetNumberOfItems())
        ),
        actor_data.address(data),
        geometry_stamp(data),
    )

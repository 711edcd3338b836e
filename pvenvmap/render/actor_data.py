"""What actors and cameras hold, read into numpy: matrices, surfaces, cell counts."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
import pyvista as pv
from vtkmodules.util.numpy_support import vtk_to_numpy

from .shape_keys import geometry_stamp

if TYPE_CHECKING:
    from collections.abc import Sequence

    from numpy.typing import ArrayLike
    from vtkmodules.vtkCommonDataModel import vtkDataSet
    from vtkmodules.vtkCommonMath import vtkMatrix4x4
    from vtkmodules.vtkRenderingCore import vtkActor, vtkProp3D, vtkRenderer, vtkRenderWindow


def matrix_to_numpy(matrix: vtkMatrix4x4) -> np.ndarray:
    """(4, 4) float copy of a ``vtkMatrix4x4``."""
    return np.array([[matrix.GetElement(i, j) for j in range(4)] for i in range(4)])


def numpy_to_matrix(m: ArrayLike) -> vtkMatrix4x4:
    """A ``vtkMatrix4x4`` of a (4, 4) float array."""
    from . import vtk_classes as vtk

    out = vtk.vtkMatrix4x4()
    out.DeepCopy([float(v) for v in np.asarray(m, dtype=float).ravel()])
    return out


def eye_to_world(renderer: vtkRenderer) -> np.ndarray:
    """(3, 3) rotation from the renderer's camera (eye) frame to the world."""
    from ..geometry.cube import eye_to_world_from_view_matrix

    view = matrix_to_numpy(renderer.GetActiveCamera().GetViewTransformMatrix())
    return eye_to_world_from_view_matrix(view)


def camera_matrices(renderer: vtkRenderer) -> tuple[np.ndarray, np.ndarray]:
    """World-to-NDC and world-to-eye matrices of a renderer's camera.

    Returns
    -------
    composite : (4, 4) float
    view : (4, 4) float
    """
    composite = composite_matrix(renderer)
    view = renderer.GetActiveCamera().GetViewTransformMatrix()
    return matrix_to_numpy(composite), matrix_to_numpy(view)


def composite_matrix(renderer: vtkRenderer) -> vtkMatrix4x4:
    """The renderer's camera's world-to-NDC matrix at the renderer's aspect (VTK's own,
    not a copy: read it before the camera changes)."""
    width, height = renderer.GetSize()
    camera = renderer.GetActiveCamera()
    return camera.GetCompositeProjectionTransformMatrix(width / max(height, 1), -1.0, 1.0)


def touch_lights(render_window: vtkRenderWindow) -> None:
    """Make every renderer of ``render_window`` send its lights to the programs it draws
    with again, after another renderer (a capture's) drew through the same programs.

    VTK shares one program per shader source between renderers and sends a renderer's
    light uniforms to it only when they are newer than the ones it last received
    (``vtkOpenGLRenderer::UpdateLightingUniforms``: the newest of its lights' and its light
    collection's times, and for a light kit its camera's).  Marking the light collection
    modified is enough, where marking the cameras modified (as this once did) also re-ran
    whatever depends on a camera: a silhouette (``add_mesh(silhouette=True)``) was remade
    on every frame, and with it every map.
    """
    renderers = render_window.GetRenderers()
    for i in range(renderers.GetNumberOfItems()):
        renderers.GetItemAsObject(i).GetLights().Modified()


def mapper_input(actor: vtkActor):
    """The data set ``actor``'s mapper draws, its pipeline brought up to date.

    PyVista feeds a mesh with active scalars, or one it smooth-shades,
    through a pipeline; until the pipeline runs (at the first render) the
    mapper's input is an empty placeholder.  ``None`` when the actor has no
    mapper or draws no single data set (a composite mapper).
    """
    mapper = actor.GetMapper() if hasattr(actor, "GetMapper") else None
    if mapper is None:
        return None
    if mapper.GetNumberOfInputConnections(0):
        mapper.GetInputAlgorithm().Update()
    data = mapper.GetInputDataObject(0, 0)
    return data if data is not None and data.IsA("vtkDataSet") else None


def surface_cell_count(data: vtkDataSet) -> int:
    """How many of ``data``'s cells are surfaces or solids (dimension >= 2).

    Vertices and lines cannot mirror anything.
    """
    from vtkmodules import vtkCommonDataModel as data_model  # noqa: N813

    vtkCellTypes = data_model.vtkCellTypes
    # VTK 9.6 moved GetDimension to vtkCellTypeUtilities
    dimension = getattr(data_model, "vtkCellTypeUtilities", vtkCellTypes).GetDimension

    if data.IsA("vtkPolyData"):
        return int(data.GetNumberOfPolys() + data.GetNumberOfStrips())
    if data.GetNumberOfCells() == 0:
        return 0
    types = vtkCellTypes()
    # VTK 9.6 renamed GetCellTypes
    distinct = getattr(data, "GetDistinctCellTypes", None) or data.GetCellTypes
    distinct(types)
    count = types.GetNumberOfTypes()
    dims = {dimension(types.GetCellType(i)) for i in range(count)}
    if max(dims, default=0) < 2:
        return 0
    if min(dims) >= 2:
        return int(data.GetNumberOfCells())
    cell_types = np.asarray(pv.wrap(data).celltypes)
    surface_types = [t for t in np.unique(cell_types) if dimension(int(t)) >= 2]
    return int(np.isin(cell_types, surface_types).sum())


def surface_problem(data: vtkDataSet) -> str | None:
    """Why ``data`` cannot be a mirror, or ``None``: it has cells but none a surface, points
    but no cells at all, or points that are not finite.  An empty data set has none."""
    kind = data.GetClassName().removeprefix("vtk")
    cells = data.GetNumberOfCells()
    if cells and surface_cell_count(data) == 0:
        return (
            "a reflector needs a surface (polygons, triangle strips or 2D/3D cells); this "
            f"{kind} has {cells} cells, none of them a surface (points or lines cannot "
            "mirror anything)"
        )
    points = data.GetNumberOfPoints()
    if points and not cells:
        return (
            f"a reflector needs surface cells; this {kind} has {points} points and no cells "
            "(a point cloud cannot mirror anything: reconstruct a surface first, e.g. "
            "delaunay_2d() or reconstruct_surface())"
        )
    if points and hasattr(data, "GetPoints") and data.GetPoints() is not None:
        coordinates = vtk_to_numpy(data.GetPoints().GetData())
        # One float64 sum is finite exactly when every coordinate is (a nan or an inf
        # carries through it; double points summing past the range are counted below):
        # a deforming million-point mesh is checked on every frame.
        with np.errstate(over="ignore", invalid="ignore"):
            total = np.add.reduce(coordinates, axis=None, dtype=np.float64)
        bad = 0
        if not np.isfinite(total):
            bad = int(np.count_nonzero(~np.isfinite(coordinates).all(axis=1)))
        if bad:
            return (
                f"a reflector's points must be finite; {bad} of this {kind}'s {points} are "
                "inf or nan"
            )
    return None


POINT_IDS = "pvenvmap_point_ids"
CELL_IDS = "pvenvmap_cell_ids"


def world_surface(actor: vtkActor, *, triangulate: bool = True) -> pv.PolyData:
    """The actor's triangulated surface in world coordinates, with point normals.

    The point and cell arrays :data:`POINT_IDS` and :data:`CELL_IDS` give each
    output point and triangle's index in the mapper's input.  With ``triangulate``
    False, a surface of polygons all of one size (a structured grid's quads) is kept as
    it is (triangulating half a million quads cost 0.05 s of the shape check).
    """
    mesh = pv.wrap(mapper_input(actor)).copy()
    mesh.point_data[POINT_IDS] = np.arange(mesh.n_points)
    mesh.cell_data[CELL_IDS] = np.arange(mesh.n_cells)
    if not isinstance(mesh, pv.PolyData):
        mesh = mesh.extract_surface(algorithm="dataset_surface")
    if not mesh.is_all_triangles and (triangulate or not _one_polygon_size(mesh)):
        mesh = mesh.triangulate()
    if "Normals" not in mesh.point_data:
        given = mesh.GetPointData().GetNormals()
        if given is not None:
            # Normals under another name (a tube's "TubeNormals"): the ones VTK shades with.
            mesh.point_data["Normals"] = vtk_to_numpy(given).copy()
        else:
            mesh = mesh.compute_normals(
                cell_normals=False, split_vertices=False, auto_orient_normals=False
            )
    return _in_world(mesh, actor)


def _in_world(surface: pv.PolyData, actor: vtkActor) -> pv.PolyData:
    """``surface`` (a copy of the actor's own) under the actor's transform; itself under an
    identity one (a million points' transform is 0.04 s)."""
    matrix = matrix_to_numpy(actor.GetMatrix())
    if np.array_equal(matrix, np.eye(4)):
        return surface
    return surface.transform(matrix, inplace=False)


def _one_polygon_size(mesh: pv.PolyData) -> bool:
    """Whether the mesh holds polygons only, all with the same number of points."""
    if mesh.n_verts or mesh.n_lines or mesh.n_strips or not mesh.GetNumberOfPolys():
        return False
    offsets = vtk_to_numpy(mesh.GetPolys().GetOffsetsArray())
    return bool(np.all(np.diff(offsets) == offsets[1] - offsets[0]))


def ray_caster(surface: pv.PolyData):
    """``cast(origins, directions) -> (n,) bool`` against a surface, with VTK's
    static cell locator (no trimesh import on the render path)."""
    from vtkmodules.vtkCommonCore import reference
    from vtkmodules.vtkCommonDataModel import vtkStaticCellLocator

    locator = vtkStaticCellLocator()
    locator.SetDataSet(surface)
    locator.BuildLocator()
    reach = 2.0 * float(surface.length or 1.0)

    def cast(origins: ArrayLike, directions: ArrayLike):
        out = np.zeros(len(origins), dtype=bool)
        t, sub = reference(0.0), reference(0)
        x, pcoords = [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
        for i, (o, d) in enumerate(zip(origins, directions, strict=True)):
            end = o + reach * d
            out[i] = bool(locator.IntersectWithLine(list(o), list(end), 0.0, t, x, pcoords, sub))
        return out

    return cast


def encloses(cast, point: ArrayLike) -> bool:
    """Whether ``point`` is shut in by a surface: nearly all rays from it
    (:data:`~pvenvmap.geometry.shape.CENTRE_ENCLOSED_FRACTION` of
    :data:`~pvenvmap.geometry.shape.CENTRE_RAYS`, spread over the sphere) meet it.  An
    open seam (a model's wings joined to its fuselage) lets a ray or two out of a body
    that is shut to every view.

    Parameters
    ----------
    cast : callable
        The surface's :func:`ray_caster`.
    point : (3,) float
        In the caster's coordinates.

    Returns
    -------
    bool
    """
    from ..geometry import shape

    directions = shape.sphere_directions(shape.CENTRE_RAYS)
    origins = np.repeat(np.asarray(point, dtype=float)[None], len(directions), axis=0)
    return bool(cast(origins, directions).mean() >= shape.CENTRE_ENCLOSED_FRACTION)


def world_points(actor: vtkActor, *, at_most: int | None = None, copy: bool = True) -> np.ndarray:
    """``(n, 3)`` float world coordinates of the points ``actor`` draws (its transform
    applied); with ``at_most``, no more than that many, evenly strided through them.  With
    ``copy`` False an actor without a transform gives its points as they are stored (often
    float32, read-only use only)."""
    data = mapper_input(actor)
    if data is None or not hasattr(data, "GetPoints") or data.GetPoints() is None:
        return np.zeros((0, 3))
    points = vtk_to_numpy(data.GetPoints().GetData())
    if at_most is not None and len(points) > at_most:
        points = points[:: -(-len(points) // int(at_most))]
    matrix = matrix_to_numpy(actor.GetMatrix())
    if np.array_equal(matrix, np.eye(4)):
        # most actors: a million points' product saved on every deformation
        return points.astype(float) if copy else points
    return points.astype(float) @ matrix[:3, :3].T + matrix[:3, 3]


def surface_distance(prop: vtkProp3D, point: ArrayLike) -> float:
    """Distance from a world point to an actor's surface (vtkCellLocator).

    The surface and its locator are kept, by the actor's :func:`change_key`, and shared by
    every reflector that asks (sixteen mirror spheres built 112 locators on their first
    frame for 18 props).

    Parameters
    ----------
    prop : vtkProp3D
    point : (3,) float
        A world point.

    Returns
    -------
    float
        World units; the distance to the prop's bounds where it has no cells to search.
    """
    from ..geometry import shape
    from . import vtk_classes as vtk

    point = np.asarray(point, dtype=float)
    kept = _distance_surface_entry(prop) if prop.IsA("vtkActor") else None
    if kept is None or kept[0] is None:
        return shape.bounds_distance(point, prop.GetBounds())
    surface, locator = kept
    if locator is None:
        locator = vtk.vtkCellLocator()
        locator.SetDataSet(surface)
        locator.BuildLocator()
        kept[1] = locator
    closest = [0.0, 0.0, 0.0]
    locator.FindClosestPoint(list(point), closest, vtk.mutable(0), vtk.mutable(0), vtk.mutable(0.0))
    return float(np.linalg.norm(np.asarray(closest) - point))


def address(vtk_object) -> str | None:
    """A VTK object's own address (None for None), to key on: a wrapper's id() changes
    whenever Python lets the wrapper go and VTK hands out a new one for the same object."""
    return None if vtk_object is None else vtk_object.__this__


def current_input(prop: vtkProp3D):
    """The data set ``prop``'s mapper holds now (None for other props), read without
    updating its pipeline: an update here would touch the prop's redraw time and recapture
    every map that shows it."""
    mapper = prop.GetMapper() if prop.IsA("vtkActor") else None
    return mapper.GetInputDataObject(0, 0) if mapper is not None else None


_TURNED_OR_SIZED_ON_SCREEN = (
    "vtkFollower",  # vtkAxisFollower too
    "vtkProp3DFollower",
    "vtkBillboardTextActor3D",
    "vtkCubeAxesActor",
)
"""Props that turn to whichever camera draws them, or are sized in pixels."""


def primitive_width(prop: vtkProp3D) -> float:
    """The pixels a prop's points or lines span across wherever it is drawn: its point size
    where it draws points, its line width where it draws lines (wires, shown edges, a data
    set's lines); 0 for a surface alone.  An assembly's widest part's.  Infinite for a prop
    that turns to each camera or is sized in pixels (a follower, a billboard, cube axes):
    what it covers in a capture's face is not what its bounds say.

    A point drawn as a sphere of 20 pixels covers 10 pixels round its centre in any view,
    a capture's faces too, whatever the data's bounds
    (:func:`pvenvmap.geometry.sizing.captured_boxes`).
    """
    if any(prop.IsA(name) for name in _TURNED_OR_SIZED_ON_SCREEN):
        return math.inf  # its bounds are the main camera's: no box holds it in every face
    if prop.IsA("vtkAssembly"):
        parts = prop.GetParts()
        widths = [
            primitive_width(parts.GetItemAsObject(i)) for i in range(parts.GetNumberOfItems())
        ]
        return max(widths, default=0.0)
    if not prop.IsA("vtkActor"):
        return 0.0
    prop_property = prop.GetProperty()
    representation = prop_property.GetRepresentation()  # 0 points, 1 wireframe, 2 surface
    if representation == 0:
        return float(prop_property.GetPointSize())
    lines = representation == 1 or bool(prop_property.GetEdgeVisibility())
    prop.GetBounds()  # brings its mapper's input up to date, as a capture's bounds do
    data = current_input(prop)
    points = False
    if data is not None and data.IsA("vtkPolyData"):
        points = data.GetNumberOfVerts() > 0
        lines = lines or data.GetNumberOfLines() > 0
    width = float(prop_property.GetLineWidth()) if lines else 0.0
    return max(width, float(prop_property.GetPointSize()) if points else 0.0)


def change_key(prop: vtkProp3D) -> tuple:
    """What caches of a prop's world-space geometry key on: its matrix and its data's
    shape (:func:`~pvenvmap.render.shape_keys.geometry_stamp`: for polygon data, not its
    colours' arrays).

    Not the prop's own MTime: VTK's render passes touch it (``SetPropertyKeys``) when a
    translucent prop first joins a frame, which changes nothing it shows.
    """
    data = current_input(prop)
    return (tuple(prop.GetMatrix().GetData()), address(data), geometry_stamp(data))


def redraw_key(prop: vtkProp3D) -> tuple:
    """What of a prop a capture shows, as a key: which prop, its visibility, placement,
    property, texture, mapper and data.

    For an actor, what its redraw time (``GetRedrawMTime``) covers, except the actor's own
    MTime, which VTK's translucent passes touch without changing anything it shows (see
    :func:`change_key`); other props key on their redraw time.
    """
    redraw_time = prop.GetRedrawMTime()  # also brings the mapper's input up to date
    if prop.IsA("vtkSkybox"):
        return _skybox_key(prop)
    if prop.IsA("vtkAssembly"):
        # Its own time is its parts', which every render of it touches (it pokes each
        # part's matrix and puts it back): keyed on that time, an assembly beside a mirror
        # remade the map on every frame.  Its placement and its parts' keys instead.
        parts = prop.GetParts()
        return (
            address(prop),
            prop.GetVisibility(),
            tuple(prop.GetMatrix().GetData()),
            tuple(redraw_key(parts.GetItemAsObject(i)) for i in range(parts.GetNumberOfItems())),
        )
    if not prop.IsA("vtkActor"):
        return (address(prop), prop.GetVisibility(), redraw_time)
    mapper = prop.GetMapper()
    if mapper is not None:
        # A mapper without a lookup table makes its default one when it first draws, which
        # marks it modified: made now, before a capture keys on it, not after.
        mapper.GetLookupTable()
    # Not its shader property, as VTK's redraw time does not count it: a reflector swaps
    # its own programs (localized's screen cache), which would recapture every other map.
    parts = (
        prop.GetProperty(),
        prop.GetBackfaceProperty(),
        prop.GetTexture(),
        prop.GetMapper(),
        current_input(prop),
    )
    return (
        *placement_key(prop),
        tuple((address(part), part.GetMTime()) if part is not None else None for part in parts),
    )


def placement_key(prop: vtkActor) -> tuple:
    """Which actor, whether it shows, whether it is forced opaque or translucent, and where
    it stands: what :func:`redraw_key` and
    :func:`~pvenvmap.render.shape_keys.depth_key` both begin with."""
    return (
        address(prop),
        prop.GetVisibility(),
        prop.GetForceOpaque(),
        prop.GetForceTranslucent(),
        tuple(prop.GetMatrix().GetData()),
    )


def frame_keys(props: Sequence[vtkProp3D], key, shared: dict | None = None) -> tuple:
    """``key(prop)`` of each of ``props`` (:func:`redraw_key`,
    :func:`~pvenvmap.render.shape_keys.depth_key`); ``shared``: the keys already made this
    frame, by ``(key, prop address)``, to reuse and add to (a renderer's reflections share
    one: sixteen mirrors would each make every prop's again)."""
    if shared is None:
        return tuple(key(p) for p in props)
    out = []
    for prop in props:
        slot = (key, prop.__this__)
        made = shared.get(slot)
        if made is None:
            made = shared[slot] = key(prop)
        out.append(made)
    return tuple(out)


def drop_frame_keys(shared: dict, prop: vtkProp3D) -> None:
    """Forget ``prop``'s keys in ``shared`` (:func:`frame_keys`): it changed itself."""
    address = prop.__this__
    for slot in [slot for slot in shared if slot[1] == address]:
        del shared[slot]


def _skybox_key(skybox) -> tuple:
    """What a skybox shows: its texture, projection and placement, not its mapper, which
    VTK's skybox marks modified when it first draws (it makes its shader then, and again
    only when the projection or the gamma correction change, which the key holds): keyed
    on the mapper, every map made on a skybox's first frame was made again on the next."""
    texture = skybox.GetTexture()
    images = ()
    if texture is not None:  # a cube map's six images are its port's connections
        images = tuple(
            texture.GetInputDataObject(0, i).GetMTime()
            for i in range(texture.GetNumberOfInputConnections(0))
        )
    return (
        address(skybox),
        skybox.GetVisibility(),
        tuple(skybox.GetMatrix().GetData()),
        skybox.GetProjection(),
        skybox.GetGammaCorrect(),
        tuple(skybox.GetFloorPlane()),
        tuple(skybox.GetFloorRight()),
        tuple(skybox.GetFloorTexCoordScale()),
        (address(texture), texture.GetMTime(), images) if texture is not None else None,
    )


DISTANCE_SURFACE_CELLS = 2_000_000
"""The most triangles the surfaces :func:`surface_distance` keeps between calls hold."""

_distance_surfaces: dict[tuple, list] = {}
"""By key, oldest first: ``[surface, its vtkCellLocator or None until asked for]``."""


def _distance_surface_entry(actor: vtkActor) -> list:
    """``[surface, locator or None]``: ``actor``'s triangulated surface in world space and
    the locator :func:`surface_distance` builds for it, shared by every reflector that asks.

    Every reflector asks how far each actor's surface is from its centre (sixteen mirror
    spheres on a floor built the floor's surface 16 times on their first frame, 0.23 s);
    the surfaces are kept, by the actor's :func:`change_key`, up to
    :data:`DISTANCE_SURFACE_CELLS` triangles (the oldest go first).  Copies of the actor's
    data only: nothing of the actor itself is held; the surface is None when the actor
    draws no single data set with cells.
    """
    key = (address(actor), *change_key(actor))
    if key in _distance_surfaces:
        entry = _distance_surfaces.pop(key)
        _distance_surfaces[key] = entry  # the most recently used
        return entry
    entry = [_world_triangles(actor), None]
    _distance_surfaces[key] = entry
    total = sum(e[0].n_cells for e in _distance_surfaces.values() if e[0] is not None)
    while total > DISTANCE_SURFACE_CELLS and len(_distance_surfaces) > 1:
        dropped = _distance_surfaces.pop(next(iter(_distance_surfaces)))[0]
        total -= dropped.n_cells if dropped is not None else 0
    return entry


def _world_triangles(actor: vtkActor) -> pv.PolyData | None:
    # The mapper's current input, not mapper_input(): as in change_key.
    mapper = actor.GetMapper()
    data = mapper.GetInputDataObject(0, 0) if mapper is not None else None
    if data is None or not data.IsA("vtkDataSet") or data.GetNumberOfCells() == 0:
        return None
    # A deep copy: filters fed the data set itself, or a shallow copy of it sharing its
    # arrays, touch its modification time (and so would recapture every map showing it).
    from . import vtk_classes as vtk

    source = data.NewInstance()
    source.DeepCopy(data)
    # VTK's filters themselves, not PyVista's wrappers of them: a third of the time
    # (sixteen mirrors build 18 of these on their first frame)
    if not source.IsA("vtkPolyData"):
        outer = vtk.vtkDataSetSurfaceFilter()
        outer.SetInputData(source)
        outer.Update()
        source = outer.GetOutput()
    triangles = vtk.vtkTriangleFilter()  # strips too
    triangles.PassVertsOff()
    triangles.PassLinesOff()
    triangles.SetInputData(source)
    triangles.Update()
    out = triangles.GetOutput()
    if out.GetNumberOfCells() == 0:
        return None
    surface = vtk.vtkPolyData()  # points and triangles, none of the data's arrays
    surface.SetPoints(out.GetPoints())
    surface.SetPolys(out.GetPolys())
    return _in_world(pv.wrap(surface), actor)

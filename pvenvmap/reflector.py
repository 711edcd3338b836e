"""One live reflection: ties a reflector actor to capture, remap and shading.

:class:`DynamicReflection` runs inside the main renderer's ``StartEvent``
(once per frame, before the main scene is drawn) and decides whether the map
must be redone.  Under the ``"auto"`` policy it recaptures only when
something the reflection shows has changed: the camera's orientation (for
view-dependent methods), the reflector's centroid, any other prop's data,
property, transform or visibility, props added or removed, the lights or the
background.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from . import cube, diagnostics, shaders, vtkutil
from ._vtk import VTK_FLAT
from .capture import CubeCapture, clipping_range, scene_props, world_lights
from .gl import QuadCopier, RenderTarget, saved_framebuffers
from .options import ReflectionOptions
from .proxies import ProxyCache
from .remap import DiscRemap
from .static_pbr import StaticEnvironment, gl_cube_frames

AUTO_MIN_FACE = 32
AUTO_MAX_FACE = 512


def auto_face_size(diameter_pixels: float) -> int:
    """Face size for a reflector ``diameter_pixels`` across on screen.

    A mirror sphere shows its sphere map at 1:1, and the sphere map's centre
    needs half a face texel per screen pixel; half the diameter, as a power
    of two within [32, 512], shows every texel the reflection can show.  An
    infinite diameter (the camera inside the reflector's bounding sphere, as
    close to a large mirror) gets the cap.
    """
    if math.isnan(diameter_pixels) or diameter_pixels <= 0:
        return AUTO_MIN_FACE
    if math.isinf(diameter_pixels):
        return AUTO_MAX_FACE
    size = power_of_two_at_least(diameter_pixels / 2.0)
    return int(min(max(size, AUTO_MIN_FACE), AUTO_MAX_FACE))


def power_of_two_at_least(x: float) -> int:
    """The smallest power of two >= ``x`` (and >= 1), exactly.

    ``2 ** ceil(log2(x))`` is not: ``log2`` rounds 32.000000000000004 to 5.

    Examples
    --------
    >>> from pvenvmap.reflector import power_of_two_at_least
    >>> [power_of_two_at_least(x) for x in (0.3, 32, 32.000000000000004, 100)]
    [1, 32, 64, 128]
    """
    return 1 << (max(math.ceil(x), 1) - 1).bit_length()


def screen_diameter(renderer, center, radius) -> float:
    """Approximate on-screen diameter (pixels) of a bounding sphere."""
    camera = renderer.GetActiveCamera()
    height = renderer.GetSize()[1]
    if camera.GetParallelProjection():
        return height * radius / camera.GetParallelScale()
    distance = np.linalg.norm(np.asarray(camera.GetPosition()) - center)
    if distance <= radius:
        return float("inf")
    half_angle = math.radians(camera.GetViewAngle()) / 2.0
    return height * radius / (math.sqrt(distance**2 - radius**2) * math.tan(half_angle))


class DynamicReflection:
    """A live mirror reflection on one actor.

    Parameters
    ----------
    renderer : vtkRenderer
        The renderer the actor is drawn in.
    actor : vtkActor
        The reflector.
    options : ReflectionOptions

    Attributes
    ----------
    captures : int
        Completed full updates of the map.
    """

    def __init__(self, renderer, actor, options: ReflectionOptions) -> None:
        # Everything that can refuse the actor runs before anything is made
        # or installed, so that a refused actor is left as it was.
        data = check_reflector(actor)
        variant = None if options.method == "pbr_static" else _shader_variant(actor, data, options)
        if variant is not None:
            shaders.fragment_replacements(variant)  # raises for a variant that cannot be drawn
        self.renderer = renderer
        self.actor = actor
        self.options = options
        self.window = renderer.GetRenderWindow()
        self.capture = CubeCapture(self.window)
        self.remap = DiscRemap(self.window, self.capture.atlas) if options.view_dependent else None
        if self.remap is not None:
            self.map_target = self.remap.target
        else:
            # The cube map shows the atlas itself; a separate copy, refreshed
            # when a capture completes, keeps a time-sliced update from
            # showing half old, half new faces.
            self.map_target = RenderTarget(self.window, depth=False)
            self._copier = QuadCopier(self.window)
        self.static = StaticEnvironment(renderer, actor) if options.method == "pbr_static" else None
        self.captures = 0
        self.proxies = ProxyCache()
        self._key = None
        self._pending_faces: list[int] = []
        self._requested = True
        self._map_frame = np.eye(3)
        self._pending_frame = np.eye(3)
        self._warned: set[str] = set()
        self._drawn_key = None
        self._props_state: tuple = ()
        self._drawn: tuple = ([], (1e-3, 1.0))
        self._radius_key = None
        self._checked_key = None
        self._others: list = []
        self._radius_value = 0.0
        self._shape = ShapeCheck()
        self._variant = variant
        if variant is not None:
            shaders.install(actor, variant)
            actor.GetProperty().SetTexture(shaders.TEXTURE_NAME, self.map_target.texture)
            self._set_uniforms(np.eye(3), scale=1.0)
        # The concavity check depends on the reflector's shape alone: done as
        # it is added (its warning then points at the add_mesh line) and
        # again whenever its shape changes.
        self._check_shape_if_changed(data)

    # -- what the map depends on -------------------------------------------------
    def centroid(self) -> np.ndarray:
        """World-space centre of the reflector's bounds (with its transform)."""
        b = np.array(self.actor.GetBounds(), dtype=float)
        return 0.5 * (b[0::2] + b[1::2])

    def _radius(self) -> float:
        """Bounding-sphere radius about the centroid (world units), cached."""
        data = vtkutil.mapper_input(self.actor)
        key = (self.actor.GetMTime(), data.GetMTime() if data is not None else None)
        if key != self._radius_key:
            points = _world_points(self.actor)
            self._radius_value = (
                float(np.max(np.linalg.norm(points - self.centroid(), axis=1)))
                if len(points)
                else 0.0
            )
            self._radius_key = key
        return self._radius_value

    def face_size(self) -> int:
        """Face edge in pixels for the next capture."""
        if self.options.resolution == "auto":
            return auto_face_size(screen_diameter(self.renderer, self.centroid(), self._radius()))
        return int(self.options.resolution)

    def map_size(self, face_size: int) -> int:
        """Sphere-map edge: twice the face size, but no more texels than show.

        A mirror sphere shows its sphere map at 1:1, so a map larger than the
        reflector's on-screen diameter (as a power of two, at least 64) is
        wasted fill.
        """
        diameter = screen_diameter(self.renderer, self.centroid(), self._radius())
        shown = (
            power_of_two_at_least(max(diameter, 64.0)) if math.isfinite(diameter) else 2 * face_size
        )
        return int(min(2 * face_size, shown))

    def _scene_key(self, props, lights, eye_to_world, face_size):
        scene = tuple((id(p), p.GetRedrawMTime(), p.GetVisibility()) for p in props)
        # World-space light parameters, not MTimes: VTK touches camera lights
        # every frame.  A headlight moves with the camera, so it does change
        # what the environment looks like.
        light_key = tuple(
            (
                light.GetPosition(),
                light.GetFocalPoint(),
                light.GetDiffuseColor(),
                light.GetIntensity(),
                light.GetPositional(),
                light.GetConeAngle(),
            )
            for light in lights
        )
        view = np.round(eye_to_world, 9).tobytes() if self.options.view_dependent else b""
        return (
            scene,
            light_key,
            tuple(self.renderer.GetBackground()),
            tuple(np.round(self.centroid(), 12)),
            view,
            face_size,
        )

    # -- per frame -----------------------------------------------------------------
    def request_update(self) -> None:
        """Recapture on the next render (the ``"manual"`` policy's trigger)."""
        self._requested = True

    def _wants_capture(self, key) -> bool:
        policy = self.options.update
        if self.static is not None:
            return self._requested  # the baseline is captured once, by definition
        if policy == "always":
            return True
        if policy in ("once", "manual"):
            return self._requested
        return self._requested or key != self._key

    def on_render(self, others=()) -> None:
        """Bring the map up to date for the frame about to be drawn.

        Parameters
        ----------
        others : iterable of DynamicReflection
            The other reflections in the same renderer; they show in this
            one's faces, and their lookups are turned to each face camera.
        """
        self._others = [o for o in others if o is not self]
        eye_to_world = vtkutil.eye_to_world(self.renderer)
        data = vtkutil.mapper_input(self.actor)
        if data is None or data.GetNumberOfPoints() == 0 or vtkutil.surface_cell_count(data) == 0:
            # Emptied for the moment: there is nothing to mirror, and the map
            # waits for the mesh to be refilled (its data change recaptures).
            self.face_view(eye_to_world)
            return
        self._update_variant(data)
        props = scene_props(self.renderer, exclude=(self.actor,))
        face_size = self.face_size()
        lights = world_lights(self.renderer)  # once a frame: the key and the capture share it
        key = self._scene_key(props, lights, eye_to_world, face_size)
        self._props_state = key[0]
        if not self._pending_faces and self._wants_capture(key):
            if key != self._checked_key:  # "always" recaptures; the checks need not repeat
                self._checked_key = key
                self.check_scene(props)
            self._check_shape_if_changed(data)
            self._pending_faces = list(range(6))
            self._pending_frame = eye_to_world if self.options.view_dependent else np.eye(3)
            self._requested = False
            self._key = key
        if self._pending_faces:
            # Time slicing spreads the updates of a map that is already
            # shown; until the first one is complete there is none to show.
            count = self.options.faces_per_frame if self.captures else 6
            faces, self._pending_faces = self._pending_faces[:count], self._pending_faces[count:]
            self._render_faces(props, lights, face_size, faces)
            if not self._pending_faces:
                self._finish_capture(face_size)
        self.face_view(eye_to_world)

    def prepare(self) -> None:
        """Give the map storage before anything can draw it.

        Another reflector's faces may draw this one before its first capture:
        its map is then the background, not an unallocated texture.
        """
        if self.static is None and self.map_target.size == (0, 0):
            self.map_target.ensure_size(1, 1)
            self.map_target.clear(self.renderer.GetBackground())

    def _update_variant(self, data) -> None:
        if self.static is not None:
            return
        variant = _shader_variant(self.actor, data, self.options)
        if variant != self._variant:
            shaders.fragment_replacements(variant)  # raises before the old one is removed
            shaders.uninstall(self.actor, self._variant)
            shaders.install(self.actor, variant)
            self._variant = variant

    def face_view(self, eye_to_world, *, parallel: bool | None = None) -> None:
        """Orient this reflector's lookup to a camera (main or capture).

        ``parallel`` defaults to the main camera's projection.
        """
        if self.static is None:
            self._set_uniforms(
                self._map_frame.T @ eye_to_world, scale=self.capture.scale, parallel=parallel
            )

    def _before_face(self, eye_to_world) -> None:
        for other in self._others:
            other.face_view(eye_to_world, parallel=False)

    def _frames(self):
        if self.static is not None:
            return gl_cube_frames()
        return cube.face_frames(self._pending_frame)

    def _render_faces(self, props, lights, face_size, faces) -> None:
        widen = self.options.seam_fix and self.static is None
        scale = cube.fov_scale(face_size) if widen else 1.0
        if self.capture.face_size not in (0, face_size):
            faces = list(range(6))  # a new atlas size invalidates every face
            self._pending_faces = []
        centroid = self.centroid()
        drawn, clip = self._drawn_and_clip(props, centroid, face_size, scale)
        self.capture.capture(
            props=drawn,
            lights=lights,
            background=self.renderer.GetBackground(),
            centroid=centroid,
            frames=self._frames(),
            face_size=face_size,
            scale=scale,
            clip=clip,
            faces=faces,
            before_face=self._before_face if self._others else None,
        )
        # The faces drew the scene's actors through the same shader programs
        # as the main view, and VTK re-sends a program's camera and light
        # uniforms only once the camera's MTime passes the time they were
        # last set: without this a still camera's frame draws the scene with
        # the last face's projection and lights.
        vtkutil.touch_cameras(self.window)

    def _drawn_and_clip(self, props, centroid, face_size: int, scale: float):
        """What the faces draw (proxies) and their clipping range, reused while
        the props, the centroid and the face size stay as they were (a camera
        orbit recaptures every frame with an unchanged scene)."""
        key = (self._props_state, tuple(centroid), face_size, scale)
        if key != self._drawn_key:
            drawn = (
                self.proxies.select(props, centroid, face_size) if self.options.decimate else props
            )
            clip = clipping_range(centroid, [p.GetBounds() for p in props], scale=scale)
            self._drawn_key, self._drawn = key, (drawn, clip)
        return self._drawn

    def _finish_capture(self, face_size: int) -> None:
        if self.static is not None:
            # The baseline is a plain cube map: no margin, read back once.
            self.static.load(self.capture.atlas.read_rgb())
        elif self.remap is None:
            atlas = self.capture.atlas
            self.map_target.ensure_size(*atlas.size)
            with saved_framebuffers(self.window):
                self._copier.copy(atlas, self.map_target, (0, 0, *atlas.size))
        if self.remap is not None:
            map_size = self.map_size(face_size)
            self.remap.set_mesh(
                self.options.subdivisions_for(face_size, map_size), self.capture.scale
            )
            self.remap.render(map_size, self.renderer.GetBackground())
        self._map_frame = self._pending_frame
        self.captures += 1

    def _set_uniforms(self, eye_to_map, *, scale: float, parallel: bool | None = None) -> None:
        if parallel is None:
            parallel = bool(self.renderer.GetActiveCamera().GetParallelProjection())
        shaders.set_uniforms(
            self.actor,
            eye_to_map=eye_to_map,
            parallel=parallel,
            reflectivity=self.options.reflectivity,
            scale=scale,
        )

    def release(self) -> None:
        """Undo everything: shaders, texture, GL resources."""
        if self.static is not None:
            self.static.release()
        else:
            shaders.uninstall(self.actor, self._variant)
            self.actor.GetProperty().RemoveTexture(shaders.TEXTURE_NAME)
        self.capture.release()
        self.proxies.clear()
        if self.remap is not None:
            self.remap.release()
        elif self.static is None:
            self.map_target.release()
            self._copier.release()

    # -- warnings ---------------------------------------------------------------------
    def check_scene(self, props) -> None:
        """Warn once per cause where the reflection is known to be wrong."""
        centroid, radius = self.centroid(), self._radius()
        near = diagnostics.NEAR_RATIO * radius
        ratio = np.inf
        for prop in props:
            if diagnostics.bounds_distance(centroid, prop.GetBounds()) >= near:
                continue
            ratio = min(ratio, _surface_distance(prop, centroid) / radius)
        if ratio < diagnostics.NEAR_RATIO:
            self._warn_once(
                "near",
                f"an object is {ratio:.2f} reflector radii from the reflector's centroid: an "
                "environment map shows it without parallax, so its reflection is misplaced "
                "(see docs/accuracy.md, 'objects near the reflector')",
            )
        camera = np.asarray(self.renderer.GetActiveCamera().GetPosition())
        if np.linalg.norm(camera - centroid) < radius:
            self._warn_once(
                "camera",
                "the camera is inside the reflector's bounding sphere: the reflection of a "
                "surface seen from inside is not meaningful",
            )

    def _check_shape_if_changed(self, data) -> None:
        if "concave" in self._warned or data is None or data.GetNumberOfPoints() == 0:
            return
        if self._shape.needs_full_check(data):
            self.check_shape()
            self._shape.record(data)

    def check_shape(self) -> None:
        """Warn if the reflector is concave (it would see itself)."""
        from .vtkutil import ray_caster, world_surface

        surface = world_surface(self.actor)
        # Cast about the reflector's own centre: far from the origin, world
        # coordinates leave too few digits for the rays' start offset.
        surface.points = surface.points - np.asarray(surface.center)
        seen = diagnostics.self_visibility(
            surface.points,
            surface.regular_faces,
            surface.point_data["Normals"],
            closed=surface.n_open_edges == 0,
            cast=ray_caster(surface),
        )
        if seen > diagnostics.CONCAVE_FRACTION:
            self._warn_once(
                "concave",
                f"the reflector is concave ({seen:.0%} of sampled mirror rays hit it again): "
                "an environment map cannot show its self-reflections",
            )

    def _warn_once(self, cause: str, message: str) -> None:
        if cause not in self._warned:
            self._warned.add(cause)
            warnings.warn(
                message,
                diagnostics.ReflectionAccuracyWarning,
                stacklevel=diagnostics.user_stacklevel(),
            )


def check_reflector(actor):
    """The data set ``actor`` draws, or a clear error if it cannot be a mirror.

    Raises
    ------
    TypeError
        The actor draws no single data set (a ``MultiBlock``, no mapper).
    ValueError
        The data set has cells but no surface (only vertices or lines).
    """
    mapper = actor.GetMapper() if hasattr(actor, "GetMapper") else None
    if mapper is None:
        raise TypeError("a reflector must be an actor with a mapper")
    if mapper.IsA("vtkCompositePolyDataMapper") or mapper.IsA("vtkCompositePolyDataMapper2"):
        raise TypeError(
            "a reflector must be a single mesh, not a MultiBlock: combine its blocks first "
            "(mesh.combine().extract_surface())"
        )
    data = vtkutil.mapper_input(actor)
    if data is None:
        raise TypeError(
            f"a reflector must draw a single data set; its mapper ({mapper.GetClassName()}) "
            "has none"
        )
    if data.GetNumberOfCells() and vtkutil.surface_cell_count(data) == 0:
        raise ValueError(
            "a reflector needs a surface (polygons, triangle strips or 2D/3D cells); this "
            f"{data.GetClassName()} has {data.GetNumberOfCells()} cells, none of them a surface "
            "(points or lines cannot mirror anything)"
        )
    return data


def _shader_variant(actor, data, options: ReflectionOptions) -> shaders.ShaderVariant:
    prop = actor.GetProperty()
    point_normals = (
        prop.GetInterpolation() != VTK_FLAT and data.GetPointData().GetNormals() is not None
    )
    return shaders.ShaderVariant(
        method=options.method,
        lit=options.reflectivity < 1.0,
        point_normals=bool(point_normals),
        edges=bool(prop.GetEdgeVisibility()),
    )


class ShapeCheck:
    """When the concavity check must run again, at a cost independent of the mesh.

    The full check casts rays against the whole surface.  A change of the
    surface's topology runs it again; a change of its points alone (a
    deformation) first scores a fixed sample of vertices and their normals
    with :func:`pvenvmap.diagnostics.tangent_plane_score`, and repeats the
    full check only if the surface has folded markedly further than when it
    was last checked.
    """

    GROWTH = 1.5
    """Score growth over the last full check's that calls for another."""

    FLOOR = 1e-3
    """Scores below this (of the sample's extent) count as convex."""

    def __init__(self) -> None:
        self._topology = None
        self._data_mtime = -1
        self._closed = True
        self._sample = np.zeros(0, dtype=int)
        self._score = 0.0

    @staticmethod
    def _topology_key(data):
        # By content, not MTime: a pipeline (PyVista's smooth shading) builds
        # new cell arrays on every update even when only the points moved.
        # A fixed sample of the connectivity keeps the key's cost constant.
        from vtkmodules.util.numpy_support import vtk_to_numpy

        key = [data.GetClassName(), data.GetNumberOfPoints(), data.GetNumberOfCells()]
        if data.IsA("vtkPolyData"):
            for cells in (data.GetPolys(), data.GetStrips()):
                ids = vtk_to_numpy(cells.GetConnectivityArray())
                pick = np.linspace(0, len(ids) - 1, min(64, len(ids))).astype(int)
                key.append((len(ids), ids[pick].tobytes()))
        else:
            key.append(data.GetMTime())
        return tuple(key)

    def needs_full_check(self, data) -> bool:
        if data.GetMTime() == self._data_mtime:
            return False
        if self._topology_key(data) != self._topology:
            return True
        score = self._sample_score(data)
        if score is None:
            return True
        self._data_mtime = data.GetMTime()
        return score > max(self.GROWTH * self._score, self.FLOOR)

    def record(self, data) -> None:
        """Remember the shape a full check has just judged."""
        self._topology = self._topology_key(data)
        self._data_mtime = data.GetMTime()
        n = data.GetNumberOfPoints()
        self._sample = np.unique(np.linspace(0, n - 1, min(200, n)).astype(int))
        self._closed = _is_closed(data)
        self._score = self._sample_score(data) or 0.0

    def _sample_score(self, data) -> float | None:
        points, normals = _sampled_points_and_normals(data, self._sample)
        if normals is None:
            return None
        return diagnostics.tangent_plane_score(points, normals, closed=self._closed)


def _is_closed(data) -> bool:
    import pyvista as pv

    mesh = pv.wrap(data)
    surface = mesh if isinstance(mesh, pv.PolyData) else mesh.extract_surface()
    return surface.n_open_edges == 0


def _sampled_points_and_normals(data, sample):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    normals = data.GetPointData().GetNormals()
    if normals is None or data.GetPoints() is None:
        return None, None
    points = vtk_to_numpy(data.GetPoints().GetData())
    return points[sample].astype(float), vtk_to_numpy(normals)[sample].astype(float)


def _world_points(actor) -> np.ndarray:
    from vtkmodules.util.numpy_support import vtk_to_numpy

    data = vtkutil.mapper_input(actor)
    if data is None or not hasattr(data, "GetPoints") or data.GetPoints() is None:
        return np.zeros((0, 3))
    points = vtk_to_numpy(data.GetPoints().GetData()).astype(float)
    matrix = vtkutil.matrix_to_numpy(actor.GetMatrix())
    return points @ matrix[:3, :3].T + matrix[:3, 3]


def _surface_distance(prop, point) -> float:
    """Distance from a world point to an actor's surface (vtkCellLocator)."""
    from . import _vtk as vtk

    data = prop.GetMapper().GetInput() if prop.IsA("vtkActor") and prop.GetMapper() else None
    if data is None or data.GetNumberOfCells() == 0:
        return diagnostics.bounds_distance(point, prop.GetBounds())
    matrix = vtkutil.matrix_to_numpy(prop.GetMatrix())
    inverse = np.linalg.inv(matrix)
    local = inverse[:3, :3] @ np.asarray(point, float) + inverse[:3, 3]
    locator = vtk.vtkCellLocator()
    locator.SetDataSet(data)
    locator.BuildLocator()
    closest = [0.0, 0.0, 0.0]
    locator.FindClosestPoint(list(local), closest, vtk.mutable(0), vtk.mutable(0), vtk.mutable(0.0))
    world = matrix[:3, :3] @ np.asarray(closest) + matrix[:3, 3]
    return float(np.linalg.norm(world - point))

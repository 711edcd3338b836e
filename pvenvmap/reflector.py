"""One live reflection: a reflector actor, its method, and when to update it.

:class:`DynamicReflection` runs inside the main renderer's ``StartEvent``
(once per frame, before the main scene is drawn) and decides whether the map
must be redone.  Under the ``"auto"`` policy it recaptures only when
something the reflection shows has changed: the camera's orientation (for
view-dependent methods), the reflector's centroid, any other prop's data,
property, transform or visibility, props added or removed, the lights or the
background.  How the map is made and shown is the method's
(:mod:`pvenvmap.methods`).
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING, Any

import numpy as np

from . import bounces, interaction, methods
from .budget import FaceBudget
from .diagnostics import SceneChecks
from .geometry import sizing
from .methods import auto
from .methods.base import CaptureJob, Method
from .options import ReflectionOptions
from .render import actor_data, shape_keys
from .render.backdrop import Backdrop, load_environment
from .render.cube_capture import scene_props, world_lights
from .render.face_culling import FaceCulling
from .render.material import Material
from .render.proxies import ProxyCache

if TYPE_CHECKING:
    from vtkmodules.vtkRenderingCore import vtkLight


if TYPE_CHECKING:
    from collections.abc import Sequence

    from vtkmodules.vtkCommonDataModel import vtkDataSet
    from vtkmodules.vtkRenderingCore import vtkActor, vtkProp3D, vtkRenderer


class DynamicReflection:
    """A live mirror reflection on one actor.

    Usually made by ``plotter.add_mesh(mesh, dynamic_reflection=...)`` and
    reached through ``plotter.reflections[actor]``.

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
    method : pvenvmap.methods.Method
        What makes and shows the map; ``method.name`` is the option's value,
        or the one ``method="auto"`` chose (:attr:`reason` says why).
    options : ReflectionOptions

    Raises
    ------
    TypeError, ValueError
        The actor cannot be a mirror, or the method cannot draw it; nothing
        has been changed on it.

    Examples
    --------
    >>> import pyvista as pv
    >>> import pvenvmap
    >>> pl = pv.Plotter(off_screen=True, window_size=(200, 200))
    >>> _ = pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    >>> mirror = pl.add_mesh(pv.Sphere(), dynamic_reflection={"resolution": 64})
    >>> reflection = pl.reflections[mirror]
    >>> reflection.method.name, reflection.captures
    ('localized', 0)
    >>> reflection.reason
    'an object is 5 reflector radii away: an environment map alone would misplace it'
    >>> _ = pl.screenshot()
    >>> reflection.captures, reflection.face_size
    (1, 64)
    >>> pl.render()  # nothing changed: no recapture
    >>> reflection.captures
    1
    >>> pl.close()
    """

    def __init__(self, renderer: vtkRenderer, actor: vtkActor, options: ReflectionOptions) -> None:
        # Everything that can refuse the actor runs before anything is made
        # or installed, so that a refused actor is left as it was.
        data = check_reflector(actor)
        self.renderer = renderer
        self.actor = actor
        self.options = options
        self.window = renderer.GetRenderWindow()
        self.checks = SceneChecks(renderer, actor)
        self._radius_key = None
        self._radius_value = 0.0
        self.choice: auto.Choice | None = None
        self._choice_key = None
        # The concavity check depends on the reflector's shape alone: done as
        # it is added (its warning then points at the add_mesh line) and
        # again whenever its shape changes; "auto" needs its answer first.
        self.checks.check_shape_if_changed(data, warn=False)
        props = self._scene_props()
        self._props_state = actor_data.frame_keys(props, actor_data.redraw_key)  # every key's
        method_class = methods.get(self._choose(data, props))
        method_class.check(actor, data, options)
        self.method: Method = self._install(method_class, data)
        self.culling = FaceCulling(actor, renderer)  # its back faces, where none shows
        self.captures = 0
        self.bounce = 0  # how many bounces behind its own scene the map is (pvenvmap.bounces)
        self._seen_maps: dict[int, int] = {}  # the others' maps its capture drew
        self.proxies = ProxyCache()
        self.backdrop = Backdrop(load_environment(options.environment))
        self._backdrop_key: tuple = ()
        self._key = None
        self._pending_views: list[int] = []
        self._requested = True
        self._map_frame = np.eye(3)
        self._pending_frame = np.eye(3)
        self._drawn_key = None
        self._capture_geometry = None  # geometry_key of the map being captured
        self._drawn: tuple = ([], (1e-3, 1.0), np.zeros((0, 6)))
        self._checked_key = None
        self._points_key = None
        self._points_problem: str | None = None
        self.captured_this_frame = False
        self.waiting_for_budget = 0  # faces an interactive budget left for later frames
        self.frames_waited = 0  # frames its changed map has waited for the budget
        self._sliced_by_budget = False  # its pending faces are what a budget left
        self._interactive = False
        self._others: list[DynamicReflection] = []
        self.checks.warn_shape()

    def _scene_props(self) -> list:
        """What the reflector can reflect: the renderer's props but itself and what its
        surface shuts in (a cube inside a mirror globe is out of reach of every mirror ray
        from its outside, and drawn in the captures it hid what lies beyond it)."""
        return self.checks.outside(scene_props(self.renderer, exclude=(self.actor,)))

    # -- which method ----------------------------------------------------------------
    def _choose(self, data: vtkDataSet, props: Sequence[vtkProp3D]) -> str:
        """The method's name: the option's, or under ``"auto"`` the one chosen now."""
        if self.options.method != auto.AUTO:
            return self.options.method
        material = Material.of(self.actor)
        key = (actor_data.change_key(self.actor), self._props_state, material)  # data included
        if key != self._choice_key or self.choice is None:
            self._choice_key = key
            self.choice = auto.choose(
                self.actor,
                props=props,
                nearest_ratio=auto.nearest_ratio(props, self.centroid(), self._radius()),
                concave=self.checks.concave,
                glossy=material.glossy,
                roughness=material.roughness,
                enclosed=self.checks.centre_enclosed,
            )
        return self.choice.name

    @property
    def reason(self) -> str:
        """Why this method draws the reflection (the option, or ``"auto"``'s reason)."""
        reason = (
            f"method={self.options.method!r} was asked for"
            if self.choice is None
            else self.choice.reason
        )
        if self.backdrop.source is not None:
            reason += f"; behind the objects: {self.backdrop.source.name}"
        if self._interactive:
            reason += (
                "; an interaction is under way: the last map is drawn without recapturing "
                "for the camera's lights, and without the search, until the still frame"
            )
            if self.waiting_for_budget:
                reason += (
                    f"; {self.waiting_for_budget} of its faces wait for the window's "
                    "interactive budget (plotter.reflections.interactive_faces)"
                )
        return reason

    def _install(self, method_class: type[Method], data: vtkDataSet) -> Method:
        method = method_class(self.renderer, self.actor, self.options)
        method.install(data)
        self.checks.solved = method.exact_for  # no warning for what the method gets right
        return method

    def _switch_method_if_chosen(self, data: vtkDataSet, props: Sequence[vtkProp3D]) -> None:
        name = self._choose(data, props)
        if name == self.method.name:
            return
        method_class = methods.get(name)
        method_class.check(self.actor, data, self.options)
        self.method.release()
        self.method = self._install(method_class, data)
        self.method.prepare(self.renderer.GetBackground())  # drawn this very frame
        self._pending_views = []
        self._requested = True
        self._map_frame = np.eye(3)

    # -- what the user can read ---------------------------------------------------
    @property
    def view_dependent(self) -> bool:
        """Whether turning the camera recaptures the map."""
        return self.method.view_dependent

    @property
    def face_size(self) -> int:
        """Capture resolution of the map shown now (0 before the first capture)."""
        return self.method.face_size

    @property
    def faces_rendered(self) -> int:
        """Capture views (cube faces) rendered so far."""
        return self.method.views_rendered

    @property
    def drawn_props(self) -> list:
        """What the capture draws: the scene's props, heavy ones as proxies."""
        return self.method.drawn_props

    def images(self) -> dict[str, np.ndarray]:
        """The method's stages as images, e.g. ``{"atlas": ..., "sphere_map": ...}``.

        Returns
        -------
        dict of str to (h, w, 3) uint8
            Row 0 at the top, as a screenshot; empty before the first capture.
        """
        return self.method.images()

    # -- what the map depends on -------------------------------------------------
    def centroid(self) -> np.ndarray:
        """World-space centre of the reflector's bounds (with its transform)."""
        b = np.array(self.actor.GetBounds(), dtype=float)
        return 0.5 * (b[0::2] + b[1::2])

    def _radius(self) -> float:
        """Bounding-sphere radius about the centroid (world units), cached."""
        actor_data.mapper_input(self.actor)  # its pipeline brought up to date
        key = actor_data.change_key(self.actor)
        if key != self._radius_key:
            points = actor_data.world_points(self.actor, copy=False)
            self._radius_value = sizing.bounding_radius(points, self.centroid())
            self._radius_key = key
        return self._radius_value

    def screen_diameter(self) -> float:
        """The reflector's bounding-sphere diameter on screen (pixels)."""
        camera = self.renderer.GetActiveCamera()
        return sizing.screen_diameter(
            camera.GetPosition(),
            self.centroid(),
            self._radius(),
            height=self.renderer.GetSize()[1],
            view_angle=camera.GetViewAngle(),
            parallel_scale=camera.GetParallelScale() if camera.GetParallelProjection() else None,
        )

    def next_face_size(self) -> int:
        """Capture resolution for the next update."""
        if self.options.resolution != "auto":
            return int(self.options.resolution)
        if self.face_size and (self.window.GetTileScale() != (1, 1) or self._interactive):
            # A tiled render (screenshot(scale=...)) draws the same world tile by tile:
            # each tile's size would change the map's and recapture it for nothing.  An
            # interactive frame (a zoom under way) keeps its map until the still frame.
            return self.face_size
        # A rough material blurs the map: its lobe needs fewer texels (geometry/ggx.py).
        return min(sizing.auto_face_size(self.screen_diameter()), self.method.face_size_cap)

    def _scene_key(self, lights: Sequence[vtkLight], eye_to_world: np.ndarray, face_size):
        scene = self._props_state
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
        view = self.method.view_key(self.renderer, eye_to_world)
        backdrop = self._backdrop_key
        if self._interactive and self._key is not None:
            # While a drag lasts the camera's own lights move with it, a gradient or image
            # backdrop turns with it, and a view-dependent map that can be looked up from
            # a turned camera (the seed's sphere map, rotated by pvenvmapEyeToMap) faces
            # away from it: what they made is kept until the still frame
            # (pvenvmap.interaction).
            light_key, backdrop = self._key[1], self._key[2]
            if self.method.kept_while_turning:
                view = self._key[5]
        return (
            scene,
            light_key,
            backdrop,
            self.method.map_key,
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
        if not self.method.live:
            return self._requested  # captured once, by definition
        if policy == "always":
            return True
        if policy in ("once", "manual"):
            return self._requested
        return self._requested or key != self._key

    def on_render(
        self, others=(), prop_keys: dict | None = None, budget: FaceBudget | None = None
    ) -> None:
        """Bring the map up to date for the frame about to be drawn.

        Parameters
        ----------
        others : iterable of DynamicReflection
            The other reflections in the same renderer; they show in this
            one's capture, and their lookups are turned to each capture camera.
        prop_keys : dict, optional
            The frame's ``actor_data.redraw_key`` and ``shape_keys.depth_key`` of each
            prop (``actor_data.frame_keys``), shared by the renderer's reflections (each
            would otherwise compute every prop's again).
            Filled here as needed.
        budget : pvenvmap.budget.FaceBudget, optional
            The faces the window's reflections may still capture this frame (an
            interactive frame's, :mod:`pvenvmap.budget`); None: no limit.
        """
        self._others = [o for o in others if o is not self]
        self.captured_this_frame = False
        self.waiting_for_budget = 0  # faces an interactive budget left for later frames
        self._interactive = interaction.interactive(self.window)
        eye_to_world = actor_data.eye_to_world(self.renderer)
        data = actor_data.mapper_input(self.actor)
        empty = data is None or data.GetNumberOfPoints() == 0
        if empty or actor_data.surface_cell_count(data) == 0:
            # Emptied for the moment: there is nothing to mirror, and the map
            # waits for the mesh to be refilled (its data change recaptures).
            self.face_view(eye_to_world)
            return
        self._check_points(data)
        props = self._scene_props()
        self._props_state = actor_data.frame_keys(props, actor_data.redraw_key, prop_keys)
        self._switch_method_if_chosen(data, props)
        self.method.update_shading(data)  # again: a method just switched to; a failure stops
        face_size = self.next_face_size()
        lights = world_lights(self.renderer)  # once a frame: the key and the capture share it
        self.method.scene_lights = lights  # a PBR material's highlights
        self._backdrop_key = self.backdrop.update(self.renderer, props)
        key = self._scene_key(lights, eye_to_world, face_size)
        if self._sliced_by_budget and not self._interactive:
            # The first still frame after a drag: what the budget left is captured anew,
            # whole, for the scene as it is now (finishing the drag's update would show a
            # map of an older scene until the next frame).
            self._pending_views, self._key, self._sliced_by_budget = [], None, False
            self._requested = self._requested or self.options.update in ("once", "manual")
        wanted = not self._pending_views and self._wants_capture(key)
        # another reflection's newer map than this one's capture drew (pvenvmap.bounces)
        due = None
        if not self._pending_views and not wanted and self.options.update == "auto":
            due = bounces.bounce_due(self._seen_maps, self._others)
        if wanted or due is not None:
            if key != self._checked_key:  # "always" recaptures; the checks need not repeat
                self._checked_key = key
                self.checks.check_scene(props, self.centroid(), self._radius())
            self.checks.check_shape_if_changed(data)
            self._pending_views = list(range(self.method.views))
            self._pending_frame = eye_to_world if self.view_dependent else np.eye(3)
            self._requested = False
            self._key = key
            self.bounce = 0 if wanted else due
            self._seen_maps = bounces.seen_maps(self._others)
        if self._pending_views:
            self._capture_some(props, lights, face_size, budget, prop_keys)
        self.face_view(eye_to_world)

    def _check_points(self, data: vtkDataSet) -> None:
        """Refuse to update from points that are not finite (a deformation gone wrong): the
        caller reports it once and shows the last map until the points are finite again."""
        key = (data.__this__, data.GetMTime())
        if key != self._points_key:
            self._points_problem = actor_data.surface_problem(data)
            self._points_key = key
        if self._points_problem is not None:
            raise ValueError(self._points_problem)

    def _capture_some(
        self,
        props: Sequence[vtkProp3D],
        lights: Sequence[vtkLight],
        face_size: int,
        budget: FaceBudget | None = None,
        prop_keys: dict | None = None,
    ) -> None:
        # Time slicing spreads the updates of a map that is already shown;
        # until the first one is complete there is none to show.
        count = self.options.faces_per_frame if self.captures else self.method.views
        # A map that only the camera it was made for can look up (planar's mirrored view)
        # follows every frame: an older one would be drawn out of register.
        follows_camera = self.view_dependent and not self.method.kept_while_turning
        if self.captures and budget is not None and not follows_camera:
            count = budget.take(min(count, len(self._pending_views)))
        if count == 0:
            self.waiting_for_budget = len(self._pending_views)
            self._sliced_by_budget = True
            self.frames_waited += 1
            return  # the last complete map stays until the budget reaches this one
        views, self._pending_views = self._pending_views[:count], self._pending_views[count:]
        if self.method.resized(face_size):
            views = list(range(self.method.views))  # a new size invalidates every view
            self._pending_views = []
        job = self._job(props, lights, face_size)
        # The depths of a map whose views were captured over several frames are one
        # scene's only if every one of them saw the same geometry (colours aside).
        geometry = (
            actor_data.frame_keys(props, shape_keys.depth_key, prop_keys),
            tuple(p.__this__ for p in self._drawn[0]),  # a prop or its proxy
            self._drawn_key[1:],
            np.asarray(self._pending_frame, dtype=float).tobytes(),
        )
        if len(views) + len(self._pending_views) == self.method.views:
            self._capture_geometry = geometry  # the first views of this map
        elif geometry != self._capture_geometry:
            self._capture_geometry = None
        job = dataclasses.replace(job, geometry_key=self._capture_geometry)
        self.captured_this_frame = True
        self.method.render_views(job, views)
        if budget is not None and budget.limited:
            self.waiting_for_budget = len(self._pending_views)  # what the budget left
            self._sliced_by_budget = bool(self._pending_views)
        self.frames_waited += 1
        if not self._pending_views:
            self.frames_waited = 0
            self.method.finish(job)  # may render more views (localized's layers)
            self._map_frame = self._pending_frame
            self.captures += 1
        # The capture drew the scene's actors through the same shader programs as the
        # main view, and VTK re-sends a renderer's light uniforms to a program only when
        # they are newer than the last it received: without this a still camera's frame
        # draws the scene with the last capture face's lights.
        actor_data.touch_lights(self.window)

    def _job(
        self, props: Sequence[vtkProp3D], lights: Sequence[vtkLight], face_size: int
    ) -> CaptureJob:
        centroid = self.centroid()
        drawn, clip, boxes = self._drawn_and_clip(
            props, centroid, face_size, self.method.capture_scale(face_size)
        )
        return CaptureJob(
            props=drawn,
            lights=lights,
            background=tuple(self.renderer.GetBackground()),
            centroid=centroid,
            face_size=face_size,
            clip=clip,
            boxes=boxes,
            map_frame=self._pending_frame,
            screen_diameter=self.screen_diameter(),
            concave=self.checks.concave,
            centre_enclosed=self.checks.centre_enclosed,
            before_view=bounces.OtherLookups(self._others) if self._others else None,
            environment=self.renderer,
        )

    def prepare(self) -> None:
        """Give the map storage before anything can draw it.

        Another reflector's capture may draw this one before its first
        update: its map is then the background, not an unallocated texture.
        """
        self.method.prepare(self.renderer.GetBackground())

    def update_shading(self) -> None:
        """Bring the reflector's program up to its material before any reflection of the
        frame captures: another's faces draw it (a mirror whose metallic changed was drawn
        in the map of the mirror updated before it with its old material, for good)."""
        data = actor_data.mapper_input(self.actor)
        if data is not None and data.GetNumberOfPoints() and actor_data.surface_cell_count(data):
            self.method.update_shading(data)  # what on_render would shade, as it would

    def face_view(
        self,
        eye_to_world: np.ndarray,
        *,
        parallel: bool | None = None,
        eye_position: np.ndarray | None = None,
    ) -> None:
        """Orient this reflector's lookup to a camera (main or capture).

        ``parallel`` defaults to the main camera's projection.
        """
        if parallel is None:
            parallel = bool(self.renderer.GetActiveCamera().GetParallelProjection())
        if eye_position is None:
            eye_position = np.asarray(self.renderer.GetActiveCamera().GetPosition(), float)
        self.method.map_frame = self._map_frame
        self.method.face_view(
            self._map_frame.T @ eye_to_world, parallel=parallel, eye_position=eye_position
        )

    def before_main_view(self, *, still: bool) -> None:
        """The last step before the main view draws (``still``: no reflection of the
        renderer captured anything this frame): the method may reuse what it drew last."""
        # a first frame's polygon mapper made by localized's rays, if drawn (3.5 ms less)
        self.culling.arm(self.checks, prime=False)
        self.method.main_view(still=still, interactive=self._interactive)
        if self.culling.pending:
            self.culling.arm(self.checks)

    def _drawn_and_clip(
        self, props: Sequence[vtkProp3D], centroid: np.ndarray, face_size: int, scale: float
    ):
        """What the capture draws (proxies), its clipping range and the boxes that hold
        what it draws, reused while the props, the centroid and the face size stay as
        they were (a camera orbit recaptures every frame with an unchanged scene)."""
        key = (self._props_state, tuple(centroid), face_size, scale)
        if key != self._drawn_key:
            drawn = (
                self.proxies.select(props, centroid, face_size) if self.options.decimate else props
            )
            clip = sizing.clipping_range(centroid, [p.GetBounds() for p in props], scale=scale)
            # what is drawn: a proxy may reach a little beyond its actor's bounds
            boxes = sizing.captured_boxes(
                [p.GetBounds() for p in drawn],
                centroid,
                texel_angle=sizing.texel_angle(face_size, scale),
                widths=[actor_data.primitive_width(p) for p in drawn],
            )
            self._drawn_key = key
            self._drawn = (drawn, clip, boxes)
        drawn, clip, boxes = self._drawn
        # What lies behind the objects (render/backdrop.py), at infinity.
        backdrop = self.backdrop.actor_for_capture(self.renderer)
        return ([*drawn, backdrop] if backdrop is not None else drawn), clip, boxes

    def release(self) -> None:
        """Undo everything: shaders, textures, GL resources."""
        self.culling.release()
        self.method.release()
        self.proxies.clear()
        self.backdrop.release(self.window)


def check_reflector(actor: Any):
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
            "(mesh.combine().extract_surface(algorithm='dataset_surface'))"
        )
    data = actor_data.mapper_input(actor)
    if data is None:
        raise TypeError(
            f"a reflector must draw a single data set; its mapper ({mapper.GetClassName()}) "
            "has none"
        )
    problem = actor_data.surface_problem(data)
    if problem is not None:
        raise ValueError(problem)
    return data

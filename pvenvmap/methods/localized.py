"""``method="localized"``: a distance-corrected cube map, for objects near the reflector.

An environment map answers "what lies in direction r" as seen from the
capture point; a mirror's fragment needs "what does the ray from *this
surface point* along r hit".  After Szirmay-Kalos et al. (2005, "Approximate
ray-tracing on the GPU with distance impostors") and GPU Gems 3, chapter 17,
the capture's depth buffer is kept as each texel's distance (:mod:`pvenvmap.render.depth_maps`),
and each fragment follows its reflected ray from its own position through
that distance map:

1. linear steps in a parameter ``s`` with ``t = L s / (1 - s)`` (dense near
   the surface, where near objects are, and reaching far walls in a few
   steps), until the ray passes behind the captured surface;
2. secant steps between the last two points to the crossing;
3. a hit whose residual is small shows the colour captured in its
   direction.  No crossing (the ray leaves into the background) or a
   crossing that is a depth discontinuity (the hit is hidden from the
   capture point) falls back to the plain cube-map lookup, never to black.

Distances are nearest-filtered, the background is a sentinel, and the start
is lifted off the surface against self-hits.  The faces are captured in world
orientation, so turning the camera needs no recapture.  Each pixel's ray is searched
once, in a pass of its own, and the main view reads the colours back
(:mod:`pvenvmap.methods.localized_deferred`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ..geometry.camera_rays import bounds_about, screen_rect
from ..geometry.sizing import captured_boxes, clipping_range, texel_angle
from ..render import screen_cache, surface_shader
from ..render.actor_data import (
    change_key,
    composite_matrix,
    matrix_to_numpy,
    touch_lights,
)
from ..render.cube_capture import CubeCapture
from ..render.depth_maps import DEPTH_GLSL, DepthMap
from ..render.framebuffers import RenderTarget
from ..render.screen_cache import ScreenCache
from .base import CaptureJob
from .cubemap import CubeMapMethod, cube_lookup_glsl
from .localized_behind import LayersBehindNearObjects
from .localized_deferred import BOXES, FLOATS, GBUFFER_IMPL, SAMPLERS, DeferredSearch
from .localized_glsl import (
    BACK_NONE,
    BACK_OBJECTS,
    BOX_SLOTS,
    HIT_GLSL,
    LOCALIZED_IMPL,
    SEARCH_GLSL,
)
from .registry import register

if TYPE_CHECKING:
    from vtkmodules.vtkCommonDataModel import vtkDataSet
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer

    from ..options import ReflectionOptions
    from ..render.surface_shader import ShaderVariant

DISTANCE_TEXTURE = "pvenvmapDistance"
SELF_TEXTURE = "pvenvmapSelfTexture"
SELF_DISTANCE_TEXTURE = "pvenvmapSelfDistance"
BACK_TEXTURE = "pvenvmapBackTexture"
BACK_DISTANCE_TEXTURE = "pvenvmapBackDistance"
SHELL_DISTANCE_TEXTURE = "pvenvmapShellDistance"
# pvenvmapScale, the first of FLOATS, is the shaded methods' own uniform.
_UNIFORMS = ("pvenvmapEyeOrigin", *FLOATS[1:], BOXES, screen_cache.RECT_UNIFORM)
UNBOUNDED = (-1e30, 1e30) * 3
"""A box that holds everything (float32 keeps it finite; rays leave it nowhere)."""
NO_BOXES = (1.0, -1.0, 1.0, -1.0, 1.0, -1.0) * BOX_SLOTS
"""The search's boxes where nothing captured has bounds: empty, met by no ray."""

_SEARCH = f"""
  vec3 pvenvmapEnvColour = pvenvmapLocalized({", ".join(SAMPLERS)},
                                             pvenvmapOrigin, pvenvmapR);
"""
_CUBE_LOOKUP = """
  vec3 pvenvmapEnvColour = texture(pvenvmapTexture, pvenvmapCubeMap(pvenvmapR)).rgb;
"""
PROGRAMS = ("search", "cached", "quick", "rays", "normals")
"""The reflector's programs (:meth:`LocalizedMethod.lookup`)."""
_WRITE_NORMALS = """
  gl_FragData[0] = vec4(0.5 + 0.5 * pvenvmapN, 1.0);
"""
_READ_CACHE = """
  vec2 pvenvmapHit = pvenvmapCached(pvenvmapScreen);
  vec3 pvenvmapEnvColour = pvenvmapHit.x < 0.25
      ? texture(pvenvmapTexture, pvenvmapCubeMap(pvenvmapR)).rgb
      : pvenvmapHitColour(pvenvmapHit, pvenvmapTexture, pvenvmapBackTexture);
"""


@register
class LocalizedMethod(LayersBehindNearObjects, CubeMapMethod):
    """``method="localized"``: the cube map searched along each fragment's own ray."""

    name: ClassVar[str] = "localized"
    parallax: ClassVar[bool] = True
    exact_for: ClassVar[frozenset[str]] = frozenset({"near", "concave"})
    uniforms: ClassVar[tuple[str, ...]] = _UNIFORMS

    def __init__(self, renderer: vtkRenderer, actor: vtkActor, options: ReflectionOptions) -> None:
        super().__init__(renderer, actor, options)
        self.distance = DepthMap(self.window)
        # The reflector's own surface seen from its centre: a second layer,
        # captured only while it is concave (it sees itself).
        self.self_capture = CubeCapture(self.window)
        self.self_map = RenderTarget(self.window)  # trades storage with its capture's atlas
        self.self_distance = DepthMap(self.window)
        self.self_layer = False
        self._self_key = None  # what the self layer was captured for
        self._self_job: CaptureJob | None = None  # the capture it was made in
        self._view: tuple | None = None  # the last face_view's arguments
        self._init_layers_behind()
        self._layers = (False, BACK_NONE)  # the layers the installed shader searches
        # the geometry key (CaptureJob.geometry_key) of the capture the depths are from
        self._distance_key = None
        self._centre = np.zeros(3)
        self._radius = 1.0
        # the boxes that hold what the layers hold, about the centre in the map's frame
        self._boxes = NO_BOXES
        self._job_boxes = None  # the scene's (CaptureJob.boxes, world) and the map's frame
        self._self_box = None  # the reflector's, padded, when its layer was captured
        # The reflection colours the main view reads, searched once per pixel.
        self.screen = ScreenCache(self.window)
        self.deferred = DeferredSearch(self.window)
        self._rays_owner = object()  # marks the shared rays target's contents as this one's
        self._rays_drawn = (0, 0, 0, 0)  # the rectangle of the rays target they fill
        self.program = "search"  # which of PROGRAMS draws the reflector now

    @classmethod
    def lookup(
        cls,
        variant: ShaderVariant,
        *,
        self_layer: bool = True,
        back_layer: int = BACK_OBJECTS,
        program: str = "search",
    ) -> list[tuple[str, str, str]]:
        """The reflector's program, one of :data:`PROGRAMS`.

        - ``"search"``: the search in the surface's own program, compiled with the layers
          captured now (the others' code, never taken, would still cost on a software
          rasterizer): for what the screen cache cannot hold (translucent, flat, edged);
        - ``"cached"``: the colours the search once per pixel found, read back from the
          screen cache (the main view's program wherever it can);
        - ``"quick"``: the plain cube-map lookup, for interactive frames and other
          reflectors' captures;
        - ``"rays"``: each fragment's ray written for the search once per pixel
          (:mod:`pvenvmap.methods.localized_deferred`);
        - ``"normals"``: the reflector's own normals, for its self layer.

        All but the first hold no search code at all: an untaken branch to it would cost
        most of what it costs taken.
        """
        if program in ("rays", "normals"):
            write = GBUFFER_IMPL if program == "rays" else _WRITE_NORMALS
            return [
                ("fragment", "//VTK::Light::Dec", "//VTK::Light::Dec\n"),
                (
                    "fragment",
                    "//VTK::Light::Impl",
                    surface_shader.VIEW_AND_REFLECT + LOCALIZED_IMPL + write,
                ),
            ]
        if program in PROGRAMS[1:]:
            read = _READ_CACHE if program == "cached" else _CUBE_LOOKUP
            extra = screen_cache.READ_GLSL + HIT_GLSL if program == "cached" else ""
            return [
                (
                    "fragment",
                    "//VTK::Light::Dec",
                    "//VTK::Light::Dec\n" + cube_lookup_glsl() + extra,
                ),
                (
                    "fragment",
                    "//VTK::Light::Impl",
                    surface_shader.lighting(variant)
                    + surface_shader.VIEW_AND_REFLECT
                    + read
                    + surface_shader.shade("pvenvmapEnvColour", variant),
                ),
            ]
        if program != PROGRAMS[0]:
            raise ValueError(f"program must be one of {PROGRAMS}, got {program!r}")
        layers = (
            f"#define PVENVMAP_SELF_LAYER {int(self_layer)}\n"
            f"#define PVENVMAP_BACK_LAYER {int(back_layer)}\n"
        )
        return [
            (
                "fragment",
                "//VTK::Light::Dec",
                "//VTK::Light::Dec\n" + layers + cube_lookup_glsl() + DEPTH_GLSL + SEARCH_GLSL,
            ),
            (
                "fragment",
                "//VTK::Light::Impl",
                surface_shader.lighting(variant)
                + surface_shader.VIEW_AND_REFLECT
                + LOCALIZED_IMPL
                + _SEARCH
                + surface_shader.shade("pvenvmapEnvColour", variant),
            ),
        ]

    def install(self, data: vtkDataSet) -> None:
        super().install(data)
        prop = self.actor.GetProperty()
        prop.SetTexture(DISTANCE_TEXTURE, self.distance.texture)
        prop.SetTexture(SELF_TEXTURE, self.self_map.texture)
        prop.SetTexture(SELF_DISTANCE_TEXTURE, self.self_distance.texture)
        prop.SetTexture(BACK_TEXTURE, self.back_map.texture)
        prop.SetTexture(BACK_DISTANCE_TEXTURE, self.back_distance.texture)
        prop.SetTexture(SHELL_DISTANCE_TEXTURE, self.shell_distance.texture)
        # VTK declares a custom uniform only once it has a value.
        self._set_search_uniforms(np.zeros(3))
        self._set_search_floats()
        self._set_screen_rect(self.screen.rect)
        prop.SetTexture(screen_cache.TEXTURE_NAME, self.screen.texture)

    def prepare(self, background) -> None:
        super().prepare(background)
        self.screen.prepare()
        for depths in (self.distance, self.self_distance, self.back_distance, self.shell_distance):
            if depths.target is None:
                depths.show_nothing()
        for target in (self.self_map, self.back_map):
            if target.size == (0, 0):
                target.ensure_size(1, 1)
                target.clear((1.0, 1.0, 1.0))

    def finish(self, job: CaptureJob) -> None:
        super().finish(job)
        self.distance.show(self.finished_atlas, *job.clip)
        self._distance_key = job.geometry_key
        self._centre = np.asarray(job.centroid, dtype=float)
        self._radius = self._current_radius()
        self._job_boxes = (job.boxes, job.map_frame)
        self._set_search_floats()  # the self layer's start offset follows the radius
        # From inside a closed body (an airplane's fuselage) the layer would hold only the
        # inside of its walls, and rays from the outside meet it falsely: no layer there.
        self.self_layer = job.concave and not job.centre_enclosed
        self._self_job = job if self.self_layer else None
        if self.self_layer:
            self._capture_self(job)
        self._update_boxes()
        self._capture_background(job)
        if (self.self_layer, self.back_layer) != self._layers:
            self._layers = (self.self_layer, self.back_layer)
            self._reinstall()
        self._set_search_floats()

    def _code_for(self, variant: ShaderVariant) -> list:
        self_layer, back_layer = self._layers
        lookup = self.lookup(
            variant, self_layer=self_layer, back_layer=back_layer, program=self.program
        )
        return surface_shader.replacements(variant, lookup)

    def main_view(self, *, still: bool, interactive: bool) -> None:
        """Before the main view draws.  While an interaction is under way, the plain
        cube-map lookup of the last map; otherwise each pixel's ray searched once into
        the screen cache, whenever the camera, the reflector or the map's geometry
        changed, and the colours at the cached hits fetched by the main view; a reflector
        that one hit per pixel cannot hold (:func:`~pvenvmap.render.screen_cache.can_cache`)
        searches in the main view itself."""
        if interactive:
            self._use("quick")
            return
        self._follow_radius()
        if self._self_job is not None:
            # The layer of itself follows the reflector where the map does not: reshaped
            # about its centre, or drawn flat, as wires or points since it was captured
            # (done already when nothing of that changed).
            self._capture_self(self._self_job)
        if not screen_cache.can_cache(self.actor):
            self._use("search")
            return
        view = screen_cache.view_key(self.renderer, self.actor)
        rays = self._rays_frame()
        key = (view, rays, self._search_inputs())
        if self.screen.key != key:
            self._search_screen((view, rays))
            self.screen.key = key
        self._use("cached")

    def _rays_frame(self) -> tuple:
        """What the rays depend on besides the view: the lookup's frame and eye (the last
        :meth:`face_view`), the capture point and the start offset (the radius)."""
        turned = self._view
        return (
            None if turned is None else tuple(np.asarray(v, dtype=float).tobytes() for v in turned),
            self._centre.tobytes(),
            self._radius,
        )

    def _search_inputs(self) -> tuple:
        """What the hits depend on besides the rays: the search's floats and the geometry
        of each layer searched, not the map's colours, which the main view fetches at the
        hits (a recapture for the lights or for colours alone searches nothing)."""
        self_layer, back_layer = self._layers
        geometry = [self._distance_key, self._self_key if self_layer else ()]
        if back_layer != BACK_NONE:
            # a layer with nothing to draw is left out of the keys: it holds nothing
            geometry += [self._layer_keys.get(name, ((), ()))[1] for name in ("back", "shell")]
        inputs = (self._layers, tuple(geometry), self._search_floats(), self._boxes)
        if any(part is None for part in geometry):
            # captured without a geometry key (over several frames): every capture counts
            inputs = (*inputs, self.views_rendered)
        return inputs

    def _current_radius(self) -> float:
        bounds = np.asarray(self.actor.GetBounds(), dtype=float)
        return max(0.5 * float(np.linalg.norm(bounds[1::2] - bounds[0::2])), 1e-12)

    def _follow_radius(self) -> None:
        """The search's steps and start offset follow the reflector's size, also where it
        changed without a capture (turned or resized about its centre: the map stays)."""
        radius = self._current_radius()
        if radius != self._radius:
            self._radius = radius
            self._set_search_floats()

    def _search_screen(self, rays_key: tuple) -> None:
        """The reflector's rays drawn alone as the main camera sees them, then searched.

        The rays are kept while ``rays_key`` (the
        :func:`~pvenvmap.render.screen_cache.view_key` and :meth:`_rays_frame`) holds and
        no other reflector of the window drew its own into the shared target since: a
        recapture alone (objects moved, the camera and the mirror still) only searches
        them again, without drawing the reflector once more.
        """
        rect = self._screen_rect()
        rays = self.deferred.rays
        key = (self._rays_owner, rays_key, rect)
        if rays.contents != key:
            self._use("rays")
            self._rays_drawn = self.screen.draw(self.actor, self.renderer, target=rays, rect=rect)
            rays.contents = key
        prop = self.actor.GetProperty()
        textures = {name: prop.GetTexture(name).GetTextureObject() for name in SAMPLERS}
        floats = dict(zip(FLOATS, self._search_floats(), strict=True))
        self.deferred.search(
            self.screen.target,
            textures,
            floats,
            boxes=self._boxes,
            rect=self._rays_drawn,
            self_layer=self._layers[0],
            back_layer=self._layers[1],
        )
        self._set_screen_rect(self.screen.rect)
        touch_lights(self.window)

    def _set_screen_rect(self, rect: tuple[int, int, int, int]) -> None:
        """Which window pixels the screen cache's texels hold, from its texel (0, 0) on."""
        uniforms = self.actor.GetShaderProperty().GetFragmentCustomUniforms()
        uniforms.SetUniform4f(screen_cache.RECT_UNIFORM, [float(v) for v in rect])

    def _screen_rect(self) -> tuple[int, int, int, int]:
        """The window pixels the reflector can cover (all of the renderer's in a tiled
        render, whose tiles VTK projects its own way)."""
        width, height = self.renderer.GetSize()
        x0, y0 = self.renderer.GetOrigin()
        viewport = (int(x0), int(y0), int(width), int(height))
        if tuple(self.window.GetTileScale()) != (1, 1):
            return viewport
        composite = matrix_to_numpy(composite_matrix(self.renderer))
        return screen_rect(self.actor.GetBounds(), composite, viewport)

    def _use(self, program: str) -> None:
        if program != self.program:
            self.program = program
            self._reinstall()

    def before_other_view(self) -> None:
        # another reflection's capture draws this one with its own camera, and the plain
        # cube-map lookup: as close to the truth there as the search ("two", 256 px: 17.7
        # against 17.6 dB) at a fraction of its cost in every face of every other capture
        self._use("quick")

    def _reinstall(self) -> None:
        """The shader again, for the layers captured now and the program in use."""
        if self._code is not None:
            self._replace_code(self._code_for(self._variant))

    def _capture_self(self, job: CaptureJob) -> None:
        """The reflector alone, its normals drawn, from its centre into the layer.

        The layer holds only the reflector's geometry, not the scene's lighting: a
        recapture for the camera's lights (every frame of a scripted orbit) keeps it.
        """
        scale = self.capture_scale(job.face_size)
        prop = self.actor.GetProperty()
        key = (
            change_key(self.actor),
            # the normals it holds are the facets' when it is drawn flat, and only its wires
            # or points are drawn in the layer when it is drawn so
            prop.GetInterpolation(),
            prop.GetRepresentation(),
            tuple(np.asarray(job.centroid, dtype=float)),
            job.face_size,
            scale,
            np.asarray(job.map_frame, dtype=float).tobytes(),
        )
        if key == self._self_key:
            return
        self._self_key = key
        bounds = self.actor.GetBounds()
        self._self_box = captured_boxes(
            [bounds], job.centroid, texel_angle=texel_angle(job.face_size, scale)
        )
        clip = clipping_range(job.centroid, [bounds], scale=scale)
        drawn_with = self.program
        self._use("normals")
        # Its normals, not its colours: a translucent reflector would be drawn through the
        # capture's translucent pass and its normals blended (a mirror bowl at opacity 0.5
        # lost its self-reflections, 3,103 pixels off the opaque one's, blended).
        forced_opaque = self.actor.GetForceOpaque()
        self.actor.ForceOpaqueOn()
        view = self._view  # the faces turn the lookup to themselves: turned back after

        def turn_to(eye_to_world: np.ndarray, eye_position: np.ndarray, **_) -> None:
            self.face_view(eye_to_world, parallel=False, eye_position=eye_position)

        try:
            self.self_capture.capture(
                props=[self.actor],
                lights=job.lights,
                background=(0.0, 0.0, 0.0),
                centroid=job.centroid,
                frames=self.frames(job.map_frame),
                face_size=job.face_size,
                scale=scale,
                clip=clip,
                before_face=turn_to,
            )
        finally:
            self.actor.SetForceOpaque(forced_opaque)
            self._use(drawn_with)
            if view is not None:
                self.face_view(view[0], parallel=view[1], eye_position=view[2])
        atlas = self.self_capture.atlas
        self.self_map.ensure_size(*atlas.size)
        atlas.exchange(self.self_map)  # the normals and depths shown, without a copy
        self.self_distance.show(self.self_map, *clip)
        self._update_boxes()  # also where it was reshaped since the map was captured

    def face_view(
        self, eye_to_map: np.ndarray, *, parallel: bool, eye_position: np.ndarray
    ) -> None:
        super().face_view(eye_to_map, parallel=parallel, eye_position=eye_position)
        self._view = (eye_to_map, parallel, eye_position)
        self._set_search_uniforms(np.asarray(eye_position, dtype=float) - self._centre)

    def _search_floats(self) -> tuple[float, ...]:
        """The search's float uniforms, in :data:`~.localized_deferred.FLOATS`' order."""
        layers = (self.distance, self.self_distance, self.back_distance, self.shell_distance)
        return (
            float(self.lookup_scale),
            self.distance.far,
            # Half the linear steps fall within two reflector radii of the surface.
            2.0 * self._radius,
            1e-4 * self._radius,
            *(depths.far for depths in layers[1:]),
            *(depths.near for depths in layers),
        )

    def _update_boxes(self) -> None:
        """The boxes that bound the search (:data:`~.localized_deferred.BOXES`): what the
        scene's capture drew, and the reflector itself where its own layer is searched."""
        if self._job_boxes is None:
            return
        world, frame = self._job_boxes
        if self.self_layer and self._self_box is not None:
            world = np.concatenate([world, self._self_box])
        # an infinite box (a prop no box holds: actor_data.primitive_width) stops no ray
        boxes = [
            bounds_about(box, self._centre, frame) if np.all(np.isfinite(box)) else UNBOUNDED
            for box in world
        ]
        values = tuple(float(v) for box in boxes for v in box)
        values += NO_BOXES[len(values) :]
        if values != self._boxes:
            self._boxes = values
            self._set_box_uniform()

    def _set_box_uniform(self) -> None:
        uniforms = self.actor.GetShaderProperty().GetFragmentCustomUniforms()
        uniforms.SetUniform1fv(BOXES, len(self._boxes), list(self._boxes))

    def _set_search_uniforms(self, eye_origin: np.ndarray) -> None:
        """The one search uniform each camera has its own of (every face of every other
        reflector's capture sets it: sixteen mirrors, 2,900 times a frame)."""
        uniforms = self.actor.GetShaderProperty().GetFragmentCustomUniforms()
        uniforms.SetUniform3f("pvenvmapEyeOrigin", [float(v) for v in eye_origin])

    def _set_search_floats(self) -> None:
        """The search's other uniforms, which change only with a capture."""
        uniforms = self.actor.GetShaderProperty().GetFragmentCustomUniforms()
        # pvenvmapScale is the shaded methods' own uniform (surface_shader.set_uniforms)
        for name, value in zip(FLOATS[1:], self._search_floats()[1:], strict=True):
            uniforms.SetUniformf(name, value)
        self._set_box_uniform()

    def images(self) -> dict[str, np.ndarray]:
        out = super().images()
        if self.distance.target is not None and self.distance.target.size != (1, 1):
            out["distance"] = self.distance.image()
        if self.self_layer and self.self_map.size != (1, 1):
            out["self_normals"] = self.self_map.read_rgb()
        if self.back_layer and self.back_map.size != (1, 1):
            out["background"] = self.back_map.read_rgb()
        return out

    def release(self) -> None:
        prop = self.actor.GetProperty()
        for name in (
            DISTANCE_TEXTURE,
            SELF_TEXTURE,
            SELF_DISTANCE_TEXTURE,
            BACK_TEXTURE,
            BACK_DISTANCE_TEXTURE,
            SHELL_DISTANCE_TEXTURE,
            screen_cache.TEXTURE_NAME,
        ):
            prop.RemoveTexture(name)
        self.screen.release()
        self.deferred.release()
        self.distance.release()
        self.self_distance.release()
        self.self_capture.release()
        self.self_map.release()
        self._self_key = None
        self._distance_key = None
        self._layer_keys = {}
        self.back_distance.release()
        self.back_capture.release()
        self.back_map.release()
        self.shell_capture.release()
        self.shell_distance.release()
        self._back_proxies.clear()
        self._distances = {}
        super().release()

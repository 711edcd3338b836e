"""``method="planar"``: an exact mirror for a flat reflector.

The scene is rendered once from the camera reflected through the mirror's
plane (the reflection as the camera's model transform), into a texture the
size of the mirror's footprint on screen, with the near plane moved onto the
mirror so that nothing behind it leaks in (:mod:`pvenvmap.geometry.mirror`).
Each mirror fragment looks its texel up with projective coordinates of its
own position, so the reflection is exact wherever the mirror shows.  Both
sides reflect, as VTK draws both sides of a surface: the one the camera is on.
"""

from __future__ import annotations

import dataclasses
import math
import warnings
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ..diagnostics import ReflectionAccuracyWarning
from ..geometry import mirror
from ..geometry.shape import even_sample
from ..render import surface_shader
from ..render import vtk_classes as vtk
from ..render.actor_data import (
    change_key,
    mapper_input,
    matrix_to_numpy,
    numpy_to_matrix,
    world_surface,
)
from ..render.cube_capture import detach_props, share_environment
from ..render.framebuffers import (
    RenderTarget,
    mirrored_winding,
    saved_framebuffers,
    virtual_window,
)
from ..render.planar_blur import PlanarBlur
from ..render.surface_shader import ShaderVariant
from .base import CaptureJob
from .registry import register
from .shaded import ShadedMethod

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


if TYPE_CHECKING:
    from collections.abc import Sequence

    from vtkmodules.vtkCommonDataModel import vtkDataSet
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer, vtkTexture

    from ..options import ReflectionOptions

MAX_EDGE = 4096
"""Largest mirror texture edge (pixels)."""

_VERTEX_DEC = "//VTK::Light::Dec\nout vec4 pvenvmapMirrorVSOutput;\n"
_VERTEX_IMPL = "//VTK::Light::Impl\n  pvenvmapMirrorVSOutput = pvenvmapMCToMirror * vertexMC;\n"
_GEOMETRY_DEC = (
    "//VTK::Light::Dec\nin vec4 pvenvmapMirrorVSOutput[];\nout vec4 pvenvmapMirrorGSOutput;\n"
)
_GEOMETRY_IMPL = "//VTK::Light::Impl\n    pvenvmapMirrorGSOutput = pvenvmapMirrorVSOutput[i];\n"
_FRAGMENT_DEC = "//VTK::Light::Dec\nin vec4 pvenvmapMirrorVSOutput;\n"
_FRAGMENT_LOOKUP = """
  vec2 pvenvmapST = pvenvmapMirrorVSOutput.xy / pvenvmapMirrorVSOutput.w * 0.5 + 0.5;
"""


def mirror_plane(actor: vtkActor) -> tuple[np.ndarray, np.ndarray, float, np.ndarray]:
    """World-space plane of a reflector: ``(center, normal, deviation, points)``.

    The normal agrees with the mesh's normals (the mirror's reflective
    side); ``deviation`` is the flatness (:func:`pvenvmap.geometry.mirror.fit_plane`);
    ``points`` are the surface's world points.
    """
    surface = world_surface(actor)
    center, normal, deviation = mirror.fit_plane(surface.points)
    normal = mirror.orient_normal(normal, surface.point_data["Normals"])
    return center, normal, deviation, np.asarray(surface.points)


PLANAR_BLUR_UP_TO = 0.35
"""Roughness from which ``planar``'s blur of its mirrored view warns: against the glossy truth
the chart's floor is 17.7 dB at 0.2 (``localized`` 18.1), 9.0 at 0.5 (``localized`` 15.4):
a wide lobe reaches outside the view."""


@register
class PlanarMethod(ShadedMethod):
    """``method="planar"``: the scene rendered from the mirrored camera; flat meshes only."""

    name: ClassVar[str] = "planar"
    view_dependent: ClassVar[bool] = True
    views: ClassVar[int] = 1
    kept_while_turning: ClassVar[bool] = False  # its view is the camera's own
    parallax: ClassVar[bool] = True
    flat_only: ClassVar[bool] = True
    exact_for: ClassVar[frozenset[str]] = frozenset({"near"})
    uniforms: ClassVar[tuple[str, ...]] = ("pvenvmapMCToMirror",)
    # Its map is no cube atlas: no PBR shading, but a rough material blurs the view
    # (render/planar_blur.py).
    shades_material: ClassVar[bool] = False

    def __init__(self, renderer: vtkRenderer, actor: vtkActor, options: ReflectionOptions) -> None:
        super().__init__(renderer, actor, options)
        self.target = RenderTarget(self.window)
        self.blur = PlanarBlur(self.window)
        self.view_renderer = vtk.vtkRenderer()
        self.view_renderer.SetRenderWindow(self.window)
        self.view_renderer.SetBackgroundAlpha(1.0)
        self.view_renderer.AutomaticLightCreationOff()
        self.view_renderer.SetUseDepthPeeling(False)
        # Skyboxes (the backdrop, a user's skybox) draw nothing under the oblique near
        # plane; they lie at infinity, behind everything, so a renderer of their own
        # draws them first under the plain projection and the view draws over them.
        self.sky_renderer = vtk.vtkRenderer()
        self.sky_renderer.SetRenderWindow(self.window)
        self.sky_renderer.SetBackgroundAlpha(1.0)
        self.sky_renderer.AutomaticLightCreationOff()
        self._skies: list = []
        self._props: list = []
        self._world_to_texture = np.eye(4)
        self._front = True
        self._plane_key = None
        self._plane: tuple[np.ndarray, np.ndarray, np.ndarray] = (
            np.zeros(3),
            np.array([0.0, 0.0, 1.0]),
            np.zeros((0, 3)),
        )
        self.views_done = 0

    # -- what it can draw ------------------------------------------------------------
    @classmethod
    def check(cls, actor: vtkActor, data: vtkDataSet, options: ReflectionOptions) -> None:
        super().check(actor, data, options)
        try:
            deviation = mirror_plane(actor)[2]
        except ValueError as error:
            raise ValueError(f"method 'planar' needs a flat reflector: {error}") from None
        if deviation > mirror.FLAT_TOLERANCE:
            raise ValueError(
                "method 'planar' needs a flat reflector; this one leaves its best plane by "
                f"{deviation:.2%} of its size (use method='auto' to choose for it)"
            )

    @classmethod
    def variant_for(
        cls,
        actor: vtkActor,
        data: vtkDataSet,
        options: ReflectionOptions,
        *,
        render_pass: bool = False,
    ) -> ShaderVariant:
        # Always lit: seen edge-on (or a parallel camera behind the plane), the mirror
        # shows its own surface.
        variant = super().variant_for(actor, data, options, render_pass=render_pass)
        return dataclasses.replace(variant, lit=True)

    @classmethod
    def lookup(cls, variant: ShaderVariant) -> list[tuple[str, str, str]]:
        shade = surface_shader.shade("texture(pvenvmapTexture, pvenvmapST).rgb", variant)
        return [
            ("vertex", "//VTK::Light::Dec", _VERTEX_DEC),
            ("vertex", "//VTK::Light::Impl", _VERTEX_IMPL),
            ("geometry", "//VTK::Light::Dec", _GEOMETRY_DEC),
            ("geometry", "//VTK::Light::Impl", _GEOMETRY_IMPL),
            ("fragment", "//VTK::Light::Dec", _FRAGMENT_DEC),
            (
                "fragment",
                "//VTK::Light::Impl",
                surface_shader.lighting(variant) + _FRAGMENT_LOOKUP + shade,
            ),
        ]

    def map_texture(self) -> vtkTexture:
        return self.target.texture

    def install(self, data: vtkDataSet) -> None:
        super().install(data)
        # VTK declares a custom uniform only once it has a value: set it
        # before the first draw compiles the shader.
        self.face_view(np.eye(3), parallel=False, eye_position=np.zeros(3))
        material = self.material
        if material.pbr and material.roughness >= PLANAR_BLUR_UP_TO:
            warnings.warn(
                "method 'planar' blurs a rough material in its mirrored view, which misses "
                f"what a lobe as wide as roughness {material.roughness:.2g}'s reaches outside "
                "that view: method='auto' gives a rough flat reflector 'localized'",
                ReflectionAccuracyWarning,
                stacklevel=2,
            )

    def _show(self, target: RenderTarget) -> None:
        """Texture the mirror with ``target``: the view, or its blur by a rough material."""
        prop = self.actor.GetProperty()
        if prop.GetTexture(surface_shader.TEXTURE_NAME) is not target.texture:
            prop.RemoveTexture(surface_shader.TEXTURE_NAME)  # VTK warns on a replacement
            prop.SetTexture(surface_shader.TEXTURE_NAME, target.texture)

    # -- per frame -------------------------------------------------------------------
    def view_key(self, renderer: vtkRenderer, eye_to_world: np.ndarray) -> bytes:
        camera = renderer.GetActiveCamera()
        size = renderer.GetSize()
        matrix = matrix_to_numpy(camera.GetCompositeProjectionTransformMatrix(1.0, -1, 1))
        placed = matrix_to_numpy(self.actor.GetMatrix())
        return b"".join(
            [
                np.round(matrix, 12).tobytes(),
                np.round(placed, 12).tobytes(),
                np.array([*size, camera.GetViewAngle()]).tobytes(),
            ]
        )

    def prepare(self, background: Sequence[float]) -> None:
        if self.target.size == (0, 0):
            self.target.ensure_size(1, 1)
            self.target.clear(background)

    def _current_plane(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Centre, reflective-side normal and outline points, redone when the mesh or
        its transform changes."""
        mapper_input(self.actor)  # its pipeline brought up to date
        key = change_key(self.actor)
        if key != self._plane_key:
            center, normal, _, points = mirror_plane(self.actor)
            self._plane, self._plane_key = (center, normal, _outline(points)), key
        return self._plane

    def render_views(self, job: CaptureJob, views: list[int]) -> None:
        camera = self.renderer.GetActiveCamera()
        center, normal, outline = self._current_plane()
        eye = np.asarray(camera.GetPosition(), dtype=float)
        if camera.GetParallelProjection():
            # Every view ray is parallel: the side is the one the rays come from.
            toward = -np.asarray(camera.GetDirectionOfProjection(), dtype=float)
        else:
            toward = eye - center
        # VTK draws both sides of a surface, so the mirror reflects on the side the camera
        # is on, as the same triangles wound the other way would.
        side = float(normal @ toward)
        self._front = abs(side) > 1e-12 * max(float(np.linalg.norm(toward)), 1e-300)
        if not self._front:
            return  # edge-on: no side to reflect
        if side < 0:
            normal = -normal
        width, height = self.renderer.GetSize()
        aspect = width / max(height, 1)
        view = matrix_to_numpy(camera.GetViewTransformMatrix())
        projection = matrix_to_numpy(camera.GetProjectionTransformMatrix(aspect, -1, 1))
        rect = mirror.footprint(outline, projection @ view)
        if rect is None:
            return  # off screen: nothing to show
        # Snapped to whole screen pixels, so that at 1:1 every texel centre is
        # a pixel centre and the lookup resamples nothing.
        rect, (pixels_w, pixels_h) = _snap(rect, width, height)
        # The main view's edges are antialiased (PyVista's MSAA); 2x2 texels
        # per pixel, averaged by the bilinear lookup, give the mirror's the same.
        samples = 2 if self.window.GetMultiSamples() > 1 else 1
        cap = MAX_EDGE if self.options.resolution == "auto" else int(self.options.resolution)
        scale = min(float(samples), cap / max(pixels_w, pixels_h))
        size = (max(1, round(pixels_w * scale)), max(1, round(pixels_h * scale)))
        cropped = mirror.crop_projection(projection, rect)
        reflect = mirror.reflection_matrix(center, normal)
        # Keep what lies beyond the mirror once mirrored: n . q <= n . c.
        plane_eye = np.linalg.inv(view).T @ np.r_[-normal, normal @ center]
        if plane_eye[3] >= 0:
            # A parallel camera placed behind the plane while looking at its front: the
            # mirrored view has no near side to clip.  Its plain surface shows.
            self._front = False
            return
        self._render(job, cropped, mirror.oblique_near_plane(cropped, plane_eye), reflect, size)
        self._world_to_texture = cropped @ view

    def _render(
        self, job: CaptureJob, lookup: ArrayLike, projection: ArrayLike, reflect: ArrayLike, size
    ) -> None:
        ren, sky = self.view_renderer, self.sky_renderer
        skies = [p for p in job.props if p.IsA("vtkSkybox")]
        props = [p for p in job.props if not p.IsA("vtkSkybox")]
        if [id(p) for p in props] != [id(p) for p in self._props]:
            detach_props(ren)
            for prop in props:
                ren.AddViewProp(prop)
            self._props = props
        if [id(p) for p in skies] != [id(p) for p in self._skies]:
            detach_props(sky)
            for prop in skies:
                sky.AddViewProp(prop)
            self._skies = skies
        ren.SetPreserveColorBuffer(bool(skies))
        for renderer in (ren, sky):
            if job.environment is not None:
                share_environment(job.environment, renderer)
        ren.RemoveAllLights()
        for light in job.lights:
            ren.AddLight(light)
        ren.SetBackground(*job.background)
        sky.SetBackground(*job.background)
        main_camera = self.renderer.GetActiveCamera()
        camera = ren.GetActiveCamera()
        camera.DeepCopy(main_camera)
        camera.SetModelTransformMatrix(numpy_to_matrix(reflect))
        camera.SetExplicitProjectionTransformMatrix(numpy_to_matrix(projection))
        camera.UseExplicitProjectionTransformMatrixOn()
        if skies:
            _place_sky_camera(sky.GetActiveCamera(), main_camera, reflect, lookup)
        self.target.ensure_size(*size)
        if job.before_view is not None:
            eye_to_world = np.linalg.inv(matrix_to_numpy(camera.GetViewTransformMatrix()))[:3, :3]
            position = reflect @ np.r_[self.renderer.GetActiveCamera().GetPosition(), 1.0]
            job.before_view(reflect[:3, :3] @ eye_to_world, position[:3])
        with (
            saved_framebuffers(self.window),
            virtual_window(self.window, *size) as virtual,
            mirrored_winding(),
        ):
            self.target.bind_for_drawing()
            for renderer in (sky, ren) if skies else (ren,):
                renderer.SetViewport(0.0, 0.0, size[0] / virtual[0], size[1] / virtual[1])
                renderer.Render()
        if self.material.glossy:
            self._show(self.blur.blur(self.target, projection, self.material.roughness))
        else:
            self._show(self.target)
        self.views_done += 1

    def finish(self, job: CaptureJob) -> None:
        """The mirrored view is the map: nothing more to do."""

    def face_view(
        self, eye_to_map: np.ndarray, *, parallel: bool, eye_position: np.ndarray
    ) -> None:
        super().face_view(eye_to_map, parallel=parallel, eye_position=eye_position)
        placed = matrix_to_numpy(self.actor.GetMatrix())
        to_texture = self._world_to_texture @ placed
        shader_property = self.actor.GetShaderProperty()
        reflectivity = self.reflectivity if self._front else 0.0
        for uniforms in (
            shader_property.GetVertexCustomUniforms(),
            shader_property.GetFragmentCustomUniforms(),
        ):
            uniforms.SetUniformf("pvenvmapReflectivity", float(reflectivity))
        # column-major, as GLSL reads it
        shader_property.GetVertexCustomUniforms().SetUniformMatrix4x4(
            "pvenvmapMCToMirror", [float(x) for x in to_texture.T.ravel()]
        )

    # -- what the user can read --------------------------------------------------------
    def images(self) -> dict[str, np.ndarray]:
        if self.target.size in ((0, 0), (1, 1)):
            return {}
        return {"mirror_view": self.target.read_rgb()}

    @property
    def face_size(self) -> int:
        return max(self.target.size)

    @property
    def views_rendered(self) -> int:
        return self.views_done

    @property
    def drawn_props(self) -> list:
        return list(self._props)

    def release(self) -> None:
        detach_props(self.view_renderer)
        detach_props(self.sky_renderer)
        self.view_renderer.RemoveAllLights()
        self._props, self._skies = [], []
        self.target.release()
        self.blur.release()
        super().release()


def _place_sky_camera(camera, main_camera, reflect: np.ndarray, projection) -> None:
    """Aim ``camera`` as the mirrored view looks, for a skybox.

    A skybox finds its directions from the camera's position and the inverse of its
    matrices, so the world-mirroring model transform of the view would leave its position
    unmirrored.  The camera placed at the mirrored eye looks the same way, but
    right-handed: its image is the mirrored one flipped in x, so its projection flips x
    back (``P F`` with ``F = diag(-1, 1, 1, 1)``).
    """
    camera.DeepCopy(main_camera)
    position = reflect @ np.r_[main_camera.GetPosition(), 1.0]
    focal = reflect @ np.r_[main_camera.GetFocalPoint(), 1.0]
    camera.SetPosition(*position[:3])
    camera.SetFocalPoint(*focal[:3])
    camera.SetViewUp(*(reflect[:3, :3] @ np.asarray(main_camera.GetViewUp(), dtype=float)))
    flip = np.diag([-1.0, 1.0, 1.0, 1.0])
    camera.SetExplicitProjectionTransformMatrix(numpy_to_matrix(np.asarray(projection) @ flip))
    camera.UseExplicitProjectionTransformMatrixOn()


def _outline(points: np.ndarray, limit: int = 4096) -> np.ndarray:
    """Enough of a flat mesh's points to bound its footprint: all of them, or a
    sample plus the corners of its bounding box when there are many."""
    if len(points) <= limit:
        return points
    pick = even_sample(len(points), limit)
    lo, hi = points.min(axis=0), points.max(axis=0)
    corners = np.array(np.meshgrid(*zip(lo, hi, strict=True))).reshape(3, -1).T
    return np.vstack([points[pick], corners])


def _snap(rect: ArrayLike, width: int, height: int):
    """``rect`` (NDC) grown to whole pixels of a ``width`` x ``height`` view, and its size."""
    x0 = math.floor((rect[0] + 1) / 2 * width)
    x1 = max(math.ceil((rect[1] + 1) / 2 * width), x0 + 1)
    y0 = math.floor((rect[2] + 1) / 2 * height)
    y1 = max(math.ceil((rect[3] + 1) / 2 * height), y0 + 1)
    snapped = (2 * x0 / width - 1, 2 * x1 / width - 1, 2 * y0 / height - 1, 2 * y1 / height - 1)
    return snapped, (x1 - x0, y1 - y0)

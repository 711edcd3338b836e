"""The six faces looked up per fragment with ``reflect()``: a cube map.

Its faces are captured in world orientation, so turning the camera needs
no recapture; the lookup rotates the eye-space reflection into the world.
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ..geometry import cube
from ..render import surface_shader
from ..render.framebuffers import RenderTarget
from .base import CaptureJob
from .cube_faces import CubeFacesMethod
from .registry import register
from .shaded import ShadedMethod

if TYPE_CHECKING:
    from collections.abc import Sequence

    from numpy.typing import ArrayLike
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer, vtkTexture

    from ..geometry.cube import FaceFrame
    from ..options import ReflectionOptions
    from ..render.surface_shader import ShaderVariant


def _vec3_array(name: str, vectors: ArrayLike) -> str:
    items = ", ".join("vec3({:.1f}, {:.1f}, {:.1f})".format(*v) for v in vectors)
    return f"const vec3 {name}[6] = vec3[6]({items});"


@functools.cache
def _default_cube_lookup_glsl() -> str:
    # made once: every program a reflector switches to includes it (sixteen mirrors
    # install 64 programs on their first frame, 0.12 ms each to generate)
    return cube_lookup_glsl(cube.face_frames())


def cube_lookup_glsl(frames: Sequence[FaceFrame] | None = None) -> str:
    """GLSL functions that look a direction up in the 2x3 atlas.

    ``pvenvmapFace(vec3 d) -> int`` (the face ``d`` falls on),
    ``pvenvmapFaceUV(vec3 d, int face) -> vec2``,
    ``pvenvmapFaceDepthUV(vec3 d, out vec2 uv) -> float`` (the depth along the face's
    axis, and the coordinates) and ``pvenvmapCubeMap(vec3 d) -> vec2`` (atlas
    coordinates, without indexed tables), with the face tables ``pvenvmapForward``,
    ``pvenvmapRight`` and ``pvenvmapUp``.
    Generated from :func:`pvenvmap.geometry.cube.face_frames` so that the
    shader and the numpy reference (:func:`pvenvmap.geometry.cube.direction_to_atlas`)
    share one definition of the faces.
    """
    if frames is None:
        return _default_cube_lookup_glsl()
    forwards = np.array([f.forward for f in frames])
    slot = {}
    for i, f in enumerate(forwards):
        axis = int(np.argmax(np.abs(f)))
        slot[(axis, f[axis] > 0)] = i
    return f"""
{_vec3_array("pvenvmapForward", forwards)}
{_vec3_array("pvenvmapRight", [f.right for f in frames])}
{_vec3_array("pvenvmapUp", [f.up for f in frames])}
int pvenvmapFace(vec3 d)
{{
  vec3 a = abs(d);
  if (a.z >= a.x && a.z >= a.y) return d.z > 0.0 ? {slot[(2, True)]} : {slot[(2, False)]};
  if (a.x >= a.y) return d.x > 0.0 ? {slot[(0, True)]} : {slot[(0, False)]};
  return d.y > 0.0 ? {slot[(1, True)]} : {slot[(1, False)]};
}}
vec2 pvenvmapFaceUV(vec3 d, int face)
{{
  float depth = dot(d, pvenvmapForward[face]);
  vec2 ab = vec2(dot(d, pvenvmapRight[face]), dot(d, pvenvmapUp[face])) / depth;
  vec2 local = 0.5 + 0.5 * ab / pvenvmapScale;
  return vec2((float(face % 3) + local.x) / 3.0, (float(face / 3) + local.y) / 2.0);
}}
{_unrolled_lookup(frames, slot)}
vec2 pvenvmapCubeMap(vec3 d)
{{
  vec2 uv;
  pvenvmapFaceDepthUV(d, uv);
  return uv;
}}"""


def _unrolled_lookup(frames: Sequence[FaceFrame], slot: dict) -> str:
    """``pvenvmapFaceDepthUV(vec3 d, out vec2 uv) -> float``: the depth of ``d`` along its
    face's axis and its atlas coordinates.

    Each face's vectors are written out as constants and the face's are picked by
    selects, without branches: indexed arrays made llvmpipe's search loop several times
    slower, and a branch per face ran every face's code (a software rasterizer executes
    a branch whenever any pixel of its block takes it; selects cut the search's cost by
    about a fifth)."""

    def vec(v):
        return "vec3({:.1f}, {:.1f}, {:.1f})".format(*v)

    def pick(attribute):
        def of(axis, positive):
            f = frames[slot[(axis, positive)]]
            if attribute == "cell":
                i = slot[(axis, positive)]
                return f"vec2({i % 3}.0, {i // 3}.0)"
            return vec(getattr(f, attribute))

        return (
            f"(zMajor ? (d.z > 0.0 ? {of(2, True)} : {of(2, False)})"
            f" : xMajor ? (d.x > 0.0 ? {of(0, True)} : {of(0, False)})"
            f" : (d.y > 0.0 ? {of(1, True)} : {of(1, False)}))"
        )

    return f"""
float pvenvmapFaceDepthUV(vec3 d, out vec2 uv)
{{
  vec3 a = abs(d);
  bool zMajor = a.z >= a.x && a.z >= a.y;
  bool xMajor = a.x >= a.y;
  float depth = dot(d, {pick("forward")});
  vec2 local = 0.5 + 0.5 * vec2(dot(d, {pick("right")}), dot(d, {pick("up")}))
                     / (depth * pvenvmapScale);
  uv = ({pick("cell")} + local) / vec2(3.0, 2.0);
  return depth;
}}
"""


@register
class CubeMapMethod(ShadedMethod, CubeFacesMethod):
    """``method="cubemap"``: the atlas itself looked up per fragment; view-independent."""

    name: ClassVar[str] = "cubemap"

    def __init__(self, renderer: vtkRenderer, actor: vtkActor, options: ReflectionOptions) -> None:
        super().__init__(renderer, actor, options)
        # The atlas itself is where the faces render; the map shown is another target,
        # which trades storage with it when a capture completes (finish), so that a
        # time-sliced update never shows half old, half new faces.  It has a depth
        # buffer, as the atlas has, for the two to trade.
        self.map_target = RenderTarget(self.window)
        # A rough material's map is the atlas convolved (into the map shown): the finished
        # atlas itself, its depths with it, is kept here while the next capture draws.
        self._convolved_atlas = RenderTarget(self.window)

    @classmethod
    def lookup(cls, variant: ShaderVariant):
        shade = surface_shader.shade(
            "texture(pvenvmapTexture, pvenvmapCubeMap(pvenvmapR)).rgb", variant
        )
        return [
            ("fragment", "//VTK::Light::Dec", "//VTK::Light::Dec\n" + cube_lookup_glsl()),
            (
                "fragment",
                "//VTK::Light::Impl",
                surface_shader.lighting(variant) + surface_shader.VIEW_AND_REFLECT + shade,
            ),
        ]

    def map_texture(self) -> vtkTexture:
        return self.map_target.texture

    @property
    def lookup_scale(self) -> float:
        return self.capture.scale

    def prepare(self, background: Sequence[float]) -> None:
        super().prepare(background)
        if self.map_target.size == (0, 0):
            self.map_target.ensure_size(1, 1)
            self.map_target.clear(background)

    @property
    def finished_atlas(self) -> RenderTarget:
        # the capture's own atlas traded places with the map shown, or the one kept (finish)
        return self._convolved_atlas if self.material.glossy else self.map_target

    def finish(self, job: CaptureJob) -> None:
        # The finished atlas becomes the map shown (or what a rough material's map is
        # convolved from), and that one the next capture's atlas: views captured over
        # several frames fill it unseen.
        atlas = self.capture.atlas
        self.map_target.ensure_size(*atlas.size)
        finished = self.finished_atlas
        finished.ensure_size(*atlas.size)
        atlas.exchange(finished)
        self.shown_atlas(finished, self.capture.scale, destination=self.map_target)

    def release(self) -> None:
        super().release()
        self.map_target.release()
        self._convolved_atlas.release()

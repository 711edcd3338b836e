"""``method="localized"``: a distance-corrected cube map, for objects near the reflector.

An environment map answers "what lies in direction r" as seen from the
capture point; a mirror's fragment needs "what does the ray from *this
surface point* along r hit".  After Szirmay-Kalos et al. (2005, "Approximate
ray-tracing on the GPU with distance impostors") and GPU Gems 3, chapter 17,
the capture also keeps each texel's depth (:mod:`pvenvmap.render.distance_pass`),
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
orientation, so turning the camera needs no recapture.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ..render import surface_shader
from ..render.distance_pass import DECODE_GLSL, DistancePass
from .base import CaptureJob
from .cubemap import CubeMapMethod, cube_lookup_glsl
from .registry import register

if TYPE_CHECKING:
    from vtkmodules.vtkCommonDataModel import vtkDataSet
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer

    from ..options import ReflectionOptions
    from ..render.surface_shader import ShaderVariant

DISTANCE_TEXTURE = "pvenvmapDistance"

LINEAR_STEPS = 12
"""Linear search steps along each reflected ray."""

SECANT_STEPS = 5
"""Secant refinements of a crossing."""

HIT_TOLERANCE = 0.04
"""A refined crossing is a hit when its gap is under this fraction of its depth
(a depth discontinuity leaves a large gap: the hit is hidden from the centre)."""

# The samplers are parameters: VTK declares them after //VTK::Light::Dec.
_SEARCH_GLSL = f"""
float pvenvmapGap(sampler2D distances, vec3 x, out vec2 uv)
{{
  // how far x lies beyond the captured surface along its face's axis (< 0: in front)
  float depth = pvenvmapFaceDepthUV(x, uv);
  float stored = pvenvmapDecodeDepth(texture(distances, uv).rgb);
  if (stored >= 0.99999) return -1e30;  // nothing captured there: the background
  return depth - stored * pvenvmapFar;
}}
vec3 pvenvmapLocalized(sampler2D colours, sampler2D distances, vec3 origin, vec3 r)
{{
  vec2 uv;
  float previousT = 0.0;
  float previousGap = pvenvmapGap(distances, origin, uv);
  if (previousGap < 0.0)
  {{
    for (int i = 1; i <= {LINEAR_STEPS}; ++i)
    {{
      float s = 0.995 * float(i) / {float(LINEAR_STEPS)};
      float t = pvenvmapSearch * s / (1.0 - s);
      float gap = pvenvmapGap(distances, origin + t * r, uv);
      if (gap >= 0.0)
      {{
        float lo = previousT, hi = t, gapLo = previousGap, gapHi = gap;
        float mid = t;
        float gapMid = gap;
        for (int k = 0; k < {SECANT_STEPS}; ++k)
        {{
          mid = lo + (hi - lo) * gapLo / (gapLo - gapHi);
          gapMid = pvenvmapGap(distances, origin + mid * r, uv);
          if (gapMid < 0.0) {{ lo = mid; gapLo = gapMid; }}
          else {{ hi = mid; gapHi = gapMid; }}
        }}
        vec3 hit = origin + mid * r;
        if (abs(gapMid) <= {HIT_TOLERANCE} * length(hit))
        {{
          return texture(colours, pvenvmapCubeMap(hit)).rgb;
        }}
        // A depth discontinuity: the ray passed behind a surface the capture
        // point sees, and what it hits is hidden from there.  The hidden side
        // most likely belongs to that occluder: show its colour.
        return texture(colours, pvenvmapCubeMap(origin + hi * r)).rgb;
      }}
      previousT = t;
      previousGap = gap;
    }}
  }}
  return texture(colours, pvenvmapCubeMap(r)).rgb;
}}
"""

_LOCALIZED_IMPL = """
  vec3 pvenvmapN = pvenvmapEyeToMap * normalize(normalVCVSOutput);
  vec3 pvenvmapOrigin = pvenvmapEyeToMap * vertexVC.xyz + pvenvmapEyeOrigin
                        + pvenvmapBias * pvenvmapN;
"""


@register
class LocalizedMethod(CubeMapMethod):
    """``method="localized"``: the cube map searched along each fragment's own ray."""

    name: ClassVar[str] = "localized"
    parallax: ClassVar[bool] = True
    exact_for: ClassVar[frozenset[str]] = frozenset({"near"})

    def __init__(self, renderer: vtkRenderer, actor: vtkActor, options: ReflectionOptions) -> None:
        super().__init__(renderer, actor, options)
        self.distance = DistancePass(self.window)
        self._far = 1.0
        self._centre = np.zeros(3)
        self._radius = 1.0

    @classmethod
    def lookup(cls, variant: ShaderVariant) -> list[tuple[str, str, str]]:
        shade = surface_shader.shade(
            "pvenvmapLocalized(pvenvmapTexture, pvenvmapDistance, pvenvmapOrigin, pvenvmapR)",
            variant,
        )
        return [
            (
                "fragment",
                "//VTK::Light::Dec",
                "//VTK::Light::Dec\n" + cube_lookup_glsl() + DECODE_GLSL + _SEARCH_GLSL,
            ),
            (
                "fragment",
                "//VTK::Light::Impl",
                surface_shader.lighting(variant)
                + surface_shader.VIEW_AND_REFLECT
                + _LOCALIZED_IMPL
                + shade,
            ),
        ]

    def install(self, data: vtkDataSet) -> None:
        super().install(data)
        self.actor.GetProperty().SetTexture(DISTANCE_TEXTURE, self.distance.target.texture)
        # VTK declares a custom uniform only once it has a value.
        self._set_search_uniforms(np.zeros(3))

    def prepare(self, background) -> None:
        super().prepare(background)
        target = self.distance.target
        if target.size == (0, 0):
            target.ensure_size(1, 1)
            target.clear((1.0, 1.0, 1.0))  # the sentinel: nothing captured

    def finish(self, job: CaptureJob) -> None:
        super().finish(job)
        near, far = job.clip
        self.distance.run(self.capture.atlas, near, far)
        self._far = float(far)
        self._centre = np.asarray(job.centroid, dtype=float)
        bounds = np.asarray(self.actor.GetBounds(), dtype=float)
        self._radius = max(0.5 * float(np.linalg.norm(bounds[1::2] - bounds[0::2])), 1e-12)

    def face_view(
        self, eye_to_map: np.ndarray, *, parallel: bool, eye_position: np.ndarray
    ) -> None:
        super().face_view(eye_to_map, parallel=parallel, eye_position=eye_position)
        self._set_search_uniforms(np.asarray(eye_position, dtype=float) - self._centre)

    def _set_search_uniforms(self, eye_origin: np.ndarray) -> None:
        uniforms = self.actor.GetShaderProperty().GetFragmentCustomUniforms()
        uniforms.SetUniform3f("pvenvmapEyeOrigin", [float(v) for v in eye_origin])
        uniforms.SetUniformf("pvenvmapFar", self._far)
        # Half the linear steps fall within two reflector radii of the surface.
        uniforms.SetUniformf("pvenvmapSearch", 2.0 * self._radius)
        uniforms.SetUniformf("pvenvmapBias", 1e-3 * self._radius)

    def images(self) -> dict[str, np.ndarray]:
        out = super().images()
        if self.distance.target.size not in ((0, 0), (1, 1)):
            out["distance"] = self.distance.target.read_rgb()
        return out

    def release(self) -> None:
        uniforms = self.actor.GetShaderProperty().GetFragmentCustomUniforms()
        for name in ("pvenvmapEyeOrigin", "pvenvmapFar", "pvenvmapSearch", "pvenvmapBias"):
            uniforms.RemoveUniform(name)
        self.actor.GetProperty().RemoveTexture(DISTANCE_TEXTURE)
        self.distance.release()
        super().release()

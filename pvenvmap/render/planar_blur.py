"""A flat mirror's view blurred by a rough material's GGX lobe (``method="planar"``).

The planar method's map is the scene rendered from the mirrored camera, a screen-aligned
image with its depth.  A rough mirror reflects about each reflected ray a lobe of
directions (:func:`pvenvmap.geometry.ggx.lobe_offsets`); seen from the eye, the lobe's
footprint on what it reaches is ``beyond * offset`` wide, ``beyond`` the distance from the
mirror to that point along the ray, which from the eye subtends ``beyond / distance`` of
the lobe's angle: a thing lying on the mirror stays sharp, the sky blurs by the whole lobe.
One quad pass reads the view's colour and depth, finds both distances for each texel from
the inverse of the view's projection (whose near plane is the mirror's plane), and averages
the colour over the lobe's offsets scaled so (64 of them, turned by a different angle at each
texel: noise rather than ghost copies of the image).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..geometry import ggx
from .framebuffers import QuadPass, RenderTarget

if TYPE_CHECKING:
    from numpy.typing import ArrayLike
    from vtkmodules.vtkRenderingCore import vtkRenderWindow

SAMPLES = 64

_FRAGMENT_SHADER = f"""//VTK::System::Dec
//VTK::Output::Dec
in vec2 sourceCoord;
uniform sampler2D source;
uniform sampler2D depths;
uniform float inverseProjection[16];  // column-major
uniform float lobe[{SAMPLES * 3}];       // x, y offsets (tangent units) and weight
uniform float focalX;
uniform float focalY;
vec3 pvenvmapUnproject(vec2 ndc, float z)
{{
  mat4 m = mat4(inverseProjection[0], inverseProjection[1], inverseProjection[2],
                inverseProjection[3], inverseProjection[4], inverseProjection[5],
                inverseProjection[6], inverseProjection[7], inverseProjection[8],
                inverseProjection[9], inverseProjection[10], inverseProjection[11],
                inverseProjection[12], inverseProjection[13], inverseProjection[14],
                inverseProjection[15]);
  vec4 p = m * vec4(ndc, z, 1.0);
  return p.xyz / p.w;
}}
void main()
{{
  vec2 ndc = sourceCoord * 2.0 - 1.0;
  float depth = texture(depths, sourceCoord).r;
  vec3 onMirror = pvenvmapUnproject(ndc, -1.0);  // the near plane is the mirror's
  float share = 1.0;  // the sky: the whole lobe
  if (depth < 1.0)
  {{
    vec3 reached = pvenvmapUnproject(ndc, depth * 2.0 - 1.0);
    float distance = length(reached);
    share = clamp((distance - length(onMirror)) / max(distance, 1e-12), 0.0, 1.0);
  }}
  vec2 scale = 0.5 * share * vec2(focalX, focalY);
  // The same offsets turned by a different angle at each texel: a fixed pattern would
  // draw each sample's copy of the image (ghosts); turned, the copies become fine noise.
  float turn = 6.283185307179586 * fract(52.9829189 * fract(dot(gl_FragCoord.xy,
                                                                vec2(0.06711056, 0.00583715))));
  mat2 rotation = mat2(cos(turn), sin(turn), -sin(turn), cos(turn));
  vec3 sum = vec3(0.0);
  for (int i = 0; i < {SAMPLES}; ++i)
  {{
    vec2 offset = rotation * vec2(lobe[3 * i], lobe[3 * i + 1]) * scale;
    sum += lobe[3 * i + 2] * texture(source, sourceCoord + offset).rgb;
  }}
  gl_FragData[0] = vec4(sum, 1.0);
}}
"""


class PlanarBlur:
    """The blurred copy of a planar mirror's view.

    Parameters
    ----------
    render_window : vtkOpenGLRenderWindow
    """

    def __init__(self, render_window: vtkRenderWindow) -> None:
        self.target = RenderTarget(render_window, depth=False)
        self._pass = QuadPass(render_window, _FRAGMENT_SHADER)
        self._lobe_key: float | None = None
        self._lobe: list[float] = []

    def blur(self, view: RenderTarget, projection: ArrayLike, roughness: float) -> RenderTarget:
        """Blur ``view`` (colour and depth, drawn with ``projection`` (4, 4)) by the lobe of
        ``roughness`` into :attr:`target`; return it."""
        if roughness != self._lobe_key:
            self._lobe = [float(v) for v in ggx.lobe_offsets(roughness, SAMPLES).ravel()]
            self._lobe_key = roughness
        projection = np.asarray(projection, dtype=float)
        inverse = np.linalg.inv(projection)
        self.target.ensure_size(*view.size)
        self._pass.draw(
            self.target,
            (0, 0, *view.size),
            view.fbo.GetColorAttachmentAsTextureObject(0),
            "source",
            textures={"depths": view.fbo.GetDepthAttachmentAsTextureObject()},
            arrays={"inverseProjection": list(inverse.T.ravel()), "lobe": self._lobe},
            focalX=projection[0, 0],
            focalY=projection[1, 1],
        )
        return self.target

    def release(self) -> None:
        """Free GL resources."""
        self.target.release()
        self._pass.release()

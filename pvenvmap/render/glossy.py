"""A captured cube atlas convolved with the GGX lobe: the map a rough reflector shows.

One quad pass per update (:class:`GlossyFilter`): every texel of the output atlas (the
capture's 2x3 layout, faces and field of view) is the average of the source atlas over the
GGX lobe about the texel's direction, importance-sampled at the Hammersley points
(:mod:`pvenvmap.geometry.ggx`, the split-sum approximation: view, normal and mirror
direction one).  A rough lobe is wide, so the capture itself is made smaller
(:func:`pvenvmap.geometry.ggx.face_size_for`) and the samples stay within a few texels of
each other; the same pass with a cosine lobe gives the irradiance a rough or dielectric
surface is lit by (:meth:`GlossyFilter.irradiance`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..geometry import cube
from .framebuffers import QuadPass, RenderTarget

if TYPE_CHECKING:
    from vtkmodules.vtkRenderingCore import vtkRenderWindow

SAMPLES = 64
"""GGX samples per output texel."""

IRRADIANCE_FACE = 8
"""Face edge of the irradiance atlas: the cosine lobe is a hemisphere wide."""

IRRADIANCE_SAMPLES = 128


def _fragment_shader(samples: int, *, cosine: bool) -> str:
    from ..methods.cubemap import cube_lookup_glsl  # the one definition of the faces

    lobe = (
        # cosine-weighted hemisphere: the irradiance's kernel (weights are then 1)
        """  float cosT = sqrt(1.0 - xi.y);
  float sinT = sqrt(xi.y);
  vec3 L = tangent * (sinT * cos(phi)) + bitangent * (sinT * sin(phi)) + n * cosT;
  float w = 1.0;"""
        if cosine
        else """  float a = roughness * roughness;
  float cosT = sqrt((1.0 - xi.y) / (1.0 + (a * a - 1.0) * xi.y));
  float sinT = sqrt(max(1.0 - cosT * cosT, 0.0));
  vec3 h = tangent * (sinT * cos(phi)) + bitangent * (sinT * sin(phi)) + n * cosT;
  vec3 L = 2.0 * dot(n, h) * h - n;
  float w = max(dot(n, L), 0.0);"""
    )
    return f"""//VTK::System::Dec
//VTK::Output::Dec
in vec2 sourceCoord;
uniform sampler2D source;
uniform float roughness;
uniform float pvenvmapScale;
{cube_lookup_glsl()}
vec2 pvenvmapHammersley(int i)
{{
  uint bits = uint(i);
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return vec2((float(i) + 0.5) / {samples}.0, float(bits) * 2.3283064365386963e-10);
}}
void main()
{{
  // this texel's direction, in the faces' own layout
  vec2 cell = sourceCoord * vec2({cube.ATLAS_COLUMNS}.0, {cube.ATLAS_ROWS}.0);
  int face = int(min(floor(cell.x), 2.0)) + 3 * int(min(floor(cell.y), 1.0));
  vec2 ab = (fract(cell) * 2.0 - 1.0) * pvenvmapScale;
  vec3 n = normalize(pvenvmapForward[face] + ab.x * pvenvmapRight[face] + ab.y * pvenvmapUp[face]);
  vec3 tangent = normalize(abs(n.z) < 0.999 ? cross(vec3(0.0, 0.0, 1.0), n)
                                            : cross(vec3(1.0, 0.0, 0.0), n));
  vec3 bitangent = cross(n, tangent);
  vec3 sum = vec3(0.0);
  float total = 0.0;
  for (int i = 0; i < {samples}; ++i)
  {{
    vec2 xi = pvenvmapHammersley(i);
    float phi = 6.283185307179586 * xi.x;
{lobe}
    if (w > 0.0)
    {{
      sum += w * texture(source, pvenvmapCubeMap(L)).rgb;
      total += w;
    }}
  }}
  gl_FragData[0] = vec4(sum / max(total, 1e-6), 1.0);
}}
"""


class GlossyFilter:
    """The GGX-convolved copy of an atlas, and the irradiance atlas.

    Parameters
    ----------
    render_window : vtkOpenGLRenderWindow
    """

    def __init__(self, render_window: vtkRenderWindow) -> None:
        self._window = render_window
        self.target = RenderTarget(render_window, depth=False)
        self.irradiance_target = RenderTarget(render_window, depth=False)
        self._lobe = QuadPass(render_window, _fragment_shader(SAMPLES, cosine=False))
        self._cosine = QuadPass(render_window, _fragment_shader(IRRADIANCE_SAMPLES, cosine=True))

    def filter(
        self,
        atlas: RenderTarget,
        *,
        roughness: float,
        scale: float,
        destination: RenderTarget | None = None,
    ) -> RenderTarget:
        """Convolve ``atlas`` (faces of ``tan(fov / 2) = scale``) with the GGX lobe of
        ``roughness`` into ``destination`` (default :attr:`target`; made the same size
        and layout); return it."""
        destination = self.target if destination is None else destination
        destination.ensure_size(*atlas.size)
        texture = atlas.fbo.GetColorAttachmentAsTextureObject(0)
        self._lobe.draw(
            destination,
            (0, 0, *atlas.size),
            texture,
            "source",
            roughness=float(roughness),
            pvenvmapScale=float(scale),
        )
        return destination

    def irradiance(self, atlas: RenderTarget, *, scale: float) -> RenderTarget:
        """The cosine-weighted average of ``atlas`` about each direction (the diffuse
        light a surface facing it receives, over pi), in :attr:`irradiance_target`:
        small faces of the same field of view."""
        size = (cube.ATLAS_COLUMNS * IRRADIANCE_FACE, cube.ATLAS_ROWS * IRRADIANCE_FACE)
        self.irradiance_target.ensure_size(*size)
        texture = atlas.fbo.GetColorAttachmentAsTextureObject(0)
        self._cosine.draw(
            self.irradiance_target,
            (0, 0, *size),
            texture,
            "source",
            roughness=1.0,
            pvenvmapScale=float(scale),
        )
        return self.irradiance_target

    def release(self) -> None:
        """Free GL resources."""
        self.target.release()
        self.irradiance_target.release()
        self._lobe.release()
        self._cosine.release()

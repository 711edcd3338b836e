"""The capture's depth turned into a distance map the reflector's shader can search.

A distance-corrected lookup (:mod:`pvenvmap.methods.localized`) needs, for
every atlas texel, how far from the capture point the surface it shows
lies.  The atlas's depth buffer holds that, non-linearly; one drawn pass
(a :class:`~pvenvmap.render.framebuffers.QuadPass`) linearises it to
the eye depth along each face's axis and packs it into the 24 bits of an
RGB8 texel, so the map lives in an ordinary colour target that is sampled
nearest (a blend of two depths is no depth).  The far plane (nothing
captured) is kept as the sentinel ``(1, 1, 1)``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from . import vtk_classes as vtk
from .framebuffers import QuadPass, RenderTarget

if TYPE_CHECKING:
    from vtkmodules.vtkRenderingCore import vtkRenderWindow

_FRAGMENT_SHADER = """//VTK::System::Dec
//VTK::Output::Dec
in vec2 sourceCoord;
uniform sampler2D depthTexture;
uniform float nearPlane;
uniform float farPlane;
void main()
{
  ivec2 texel = ivec2(sourceCoord * vec2(textureSize(depthTexture, 0)));
  float d = texelFetch(depthTexture, texel, 0).r;
  if (d >= 1.0) { gl_FragData[0] = vec4(1.0); return; }
  float ndc = 2.0 * d - 1.0;
  float z = 2.0 * nearPlane * farPlane / (farPlane + nearPlane - ndc * (farPlane - nearPlane));
  float v = clamp(z / farPlane, 0.0, 1.0) * 16777214.0;
  float high = floor(v / 65536.0);
  float middle = floor((v - high * 65536.0) / 256.0);
  float low = v - high * 65536.0 - middle * 256.0;
  gl_FragData[0] = vec4(high, middle, low, 255.0) / 255.0;
}
"""

# GLSL that reads the map back: the eye depth along the face's axis, in
# units of the far plane; 1.0 or more where nothing was captured.
DECODE_GLSL = """
float pvenvmapDecodeDepth(vec3 texel)
{
  // The bytes' weights applied to the normalized channels directly: rounding each to its
  // byte first changes no depth by more than a float's last bit, and cost the search a
  // twentieth of its time (llvmpipe, the chart's bowl).
  return dot(texel, vec3(255.0 * 65536.0, 255.0 * 256.0, 255.0) / 16777214.0);
}
"""


class DistancePass:
    """Linearise an atlas's depth into a packed, nearest-sampled distance map.

    Parameters
    ----------
    render_window : vtkOpenGLRenderWindow
    """

    def __init__(self, render_window: vtkRenderWindow) -> None:
        self._pass = QuadPass(render_window, _FRAGMENT_SHADER)
        self.target = RenderTarget(render_window, depth=False)

    def run(self, atlas: RenderTarget, near: float, far: float) -> None:
        """Fill :attr:`target` (the atlas's size) from ``atlas``'s depth, captured with
        clipping range ``(near, far)``."""
        if self.target.ensure_size(*atlas.size):
            texture = self.target.fbo.GetColorAttachmentAsTextureObject(0)
            texture.SetMinificationFilter(vtk.vtkTextureObject.Nearest)
            texture.SetMagnificationFilter(vtk.vtkTextureObject.Nearest)
            self.target.texture.InterpolateOff()
        self._pass.draw(
            self.target,
            (0, 0, *atlas.size),
            atlas.fbo.GetDepthAttachmentAsTextureObject(),
            "depthTexture",
            nearPlane=near,
            farPlane=far,
        )

    def release(self) -> None:
        """Free the map and the vertex array (the program belongs to the window's cache)."""
        self._pass.release()
        self.target.release()

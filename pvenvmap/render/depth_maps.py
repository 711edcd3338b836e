"""A capture's depth buffer as the distance map the reflector's shader searches.

A distance-corrected lookup (:mod:`pvenvmap.methods.localized`) needs, for every atlas
texel, how far from the capture point the surface it shows lies.  The depth buffer the
capture drew holds that already: the value ``d`` of a face drawn with clipping range
``(near, far)`` is the eye depth along the face's axis

    z = 2 near far / (far + near - (2 d - 1) (far - near)),

the perspective projection undone.  So the search samples the depth attachment itself
(nearest: a blend of two depths is no depth) and linearises each lookup
(:data:`DEPTH_GLSL`): no pass, no texture of its own, nothing to redo when a capture is
drawn again.  The far plane itself (``d = 1``, nothing captured) is the background.

The projection's own form, not the one that keeps ``1 - d`` exact
(``near / (k + (1 - d)(1 - k))``, ``k = near / far``): at the reflector's own layer, whose
near plane is 1e-5 of its far one (its centre is inside its bounds), that form is the more
precise (a mean error of -0.0007 % against -0.15 %, 0.08 % against 0.16 % in size, the
depths sampled as 32-bit floats), yet the chart's bowl lost 0.0 to 0.33 dB with it over six
views: the search's margins at its own surface were measured with this one.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from . import vtk_classes as vtk
from .framebuffers import RenderTarget

if TYPE_CHECKING:
    from vtkmodules.vtkRenderingCore import vtkRenderWindow

DEPTH_GLSL = """
float pvenvmapEyeDepth(float stored, float near, float far)
{
  // the eye depth along the face's axis of a depth-buffer value (render/depth_maps.py);
  // 1e30 where nothing was captured: the background
  if (stored >= 1.0) return 1e30;
  return 2.0 * near * far / (far + near - (2.0 * stored - 1.0) * (far - near));
}
"""
"""GLSL: ``pvenvmapEyeDepth(float stored, float near, float far) -> float``."""


def eye_depth(stored, near: float, far: float) -> np.ndarray:
    """The eye depth of depth-buffer values, as :data:`DEPTH_GLSL` computes it.

    Parameters
    ----------
    stored : (...) float
        Depth-buffer values in [0, 1] of a face drawn with clipping range ``(near, far)``.
    near, far : float

    Returns
    -------
    (...) float
        The depth along the face's axis; ``inf`` where ``stored`` is 1 (nothing captured).

    Examples
    --------
    >>> from pvenvmap.render.depth_maps import eye_depth
    >>> [float(z) for z in eye_depth([0.0, 1.0], 0.5, 10.0)]
    [0.5, inf]
    """
    d = np.asarray(stored, dtype=float)
    z = 2.0 * near * far / (far + near - (2.0 * d - 1.0) * (far - near))
    return np.where(d >= 1.0, np.inf, z)


class DepthMap:
    """The depths of one layer of captures, as a texture for the reflector's property.

    :attr:`texture` is bound once; :meth:`show` points it at the depth attachment of the
    target that holds the layer's capture now (its storage moves between targets as
    captures finish, :meth:`RenderTarget.exchange`), with the clipping range it was drawn
    with, and :meth:`show_nothing` at one texel of the far plane.

    Parameters
    ----------
    render_window : vtkOpenGLRenderWindow
    """

    def __init__(self, render_window: vtkRenderWindow) -> None:
        self._window = render_window
        self.texture = vtk.vtkOpenGLTexture()
        self.texture.InterpolateOff()
        self.texture.RepeatOff()
        self.texture.EdgeClampOn()
        self.texture.MipmapOff()
        self.near, self.far = 1e-3, 1.0
        self.target: RenderTarget | None = None  # what it shows
        self._nothing: RenderTarget | None = None  # one texel at the far plane

    def show(self, target: RenderTarget, near: float, far: float) -> None:
        """Show ``target``'s depths, drawn with clipping range ``(near, far)``."""
        depths = target.fbo.GetDepthAttachmentAsTextureObject()
        if depths is None:
            raise ValueError("the target has no depth attachment to show")
        depths.SetMinificationFilter(vtk.vtkTextureObject.Nearest)
        depths.SetMagnificationFilter(vtk.vtkTextureObject.Nearest)
        depths.SetWrapS(vtk.vtkTextureObject.ClampToEdge)
        depths.SetWrapT(vtk.vtkTextureObject.ClampToEdge)
        depths.SetDepthTextureCompare(False)
        if self.texture.GetTextureObject() is not depths:
            self.texture.SetTextureObject(depths)
            self.texture.Modified()
        self.target = target
        self.near, self.far = float(near), float(far)

    def show_nothing(self) -> None:
        """Show one texel of the far plane: nothing captured in any direction."""
        if self._nothing is None:
            self._nothing = RenderTarget(self._window)
            self._nothing.ensure_size(1, 1)
            self._nothing.clear((1.0, 1.0, 1.0))
        self.show(self._nothing, 1e-3, 1.0)

    def image(self) -> np.ndarray:
        """The depths shown, as an image: eye depth over the far plane in grey, white where
        nothing was captured.

        Returns
        -------
        (h, w, 3) uint8
            Row 0 at the top.
        """
        if self.target is None:
            raise RuntimeError("no depths shown yet")
        z = eye_depth(self.target.read_depth(), self.near, self.far) / self.far
        grey = np.round(255.0 * np.clip(z, 0.0, 1.0)).astype(np.uint8)
        return np.repeat(grey[..., None], 3, axis=-1)

    def release(self) -> None:
        """Let go of the depths shown (their targets own them) and free the far-plane texel."""
        self.texture.SetTextureObject(None)
        self.target = None
        if self._nothing is not None:
            self._nothing.release()
            self._nothing = None

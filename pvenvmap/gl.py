"""OpenGL plumbing over VTK's framebuffer and texture objects.

Everything here runs inside the plotter's own GL context: capture renderers
are given the plotter's render window with ``SetRenderWindow`` (not added to
it), render into :class:`RenderTarget` framebuffers, and the colour
attachments are handed to actors as textures.  Nothing is read back to the
CPU unless :meth:`RenderTarget.read_rgb` is called.
"""

from __future__ import annotations

import contextlib

import numpy as np

from . import _vtk as vtk

GL_READ_FRAMEBUFFER = 0x8CA8
GL_DRAW_FRAMEBUFFER = 0x8CA9
GL_COLOR_BUFFER_BIT = 0x4000
GL_NEAREST = 0x2600
GL_SCISSOR_TEST = 0x0C11


class RenderTarget:
    """A framebuffer with one RGBA8 colour texture and a depth buffer.

    Parameters
    ----------
    render_window : vtkOpenGLRenderWindow
        Window whose context owns the framebuffer.
    depth : bool, default: True
        Whether to attach a depth buffer.
    """

    def __init__(self, render_window, *, depth: bool = True) -> None:
        self._window = render_window
        self._depth = depth
        self.fbo = vtk.vtkOpenGLFramebufferObject()
        self.fbo.SetContext(render_window)
        self.size = (0, 0)
        self.texture = vtk.vtkOpenGLTexture()
        self.texture.InterpolateOn()
        self.texture.RepeatOff()
        self.texture.EdgeClampOn()
        self.texture.MipmapOff()

    def ensure_size(self, width: int, height: int) -> bool:
        """(Re)allocate storage for ``width`` x ``height``; True if it changed."""
        if (width, height) == self.size:
            return False
        state = self._window.GetState()
        state.PushFramebufferBindings()
        try:
            if self.size == (0, 0):
                self.fbo.PopulateFramebuffer(
                    width, height, True, 1, vtk.VTK_UNSIGNED_CHAR, self._depth, 24, 0, False
                )
            else:
                self.fbo.Resize(width, height)
        finally:
            state.PopFramebufferBindings()
        self.size = (width, height)
        tobj = self.fbo.GetColorAttachmentAsTextureObject(0)
        tobj.SetMinificationFilter(vtk.vtkTextureObject.Linear)
        tobj.SetMagnificationFilter(vtk.vtkTextureObject.Linear)
        tobj.SetWrapS(vtk.vtkTextureObject.ClampToEdge)
        tobj.SetWrapT(vtk.vtkTextureObject.ClampToEdge)
        self.texture.SetTextureObject(tobj)
        self.texture.Modified()
        return True

    def bind_for_drawing(self) -> None:
        """Make this the draw framebuffer (callers push/pop the bindings)."""
        self.fbo.Bind(GL_DRAW_FRAMEBUFFER)
        self.fbo.ActivateDrawBuffer(0)

    def read_rgb(self) -> np.ndarray:
        """Copy the colour attachment to the CPU (for tests and benchmarks).

        Returns
        -------
        (height, width, 3) uint8
            Row 0 is the top of the image.
        """
        width, height = self.size
        if width == 0:
            raise RuntimeError("nothing has been rendered into this target yet")
        self._window.MakeCurrent()
        pbo = self.fbo.GetColorAttachmentAsTextureObject(0).Download()
        rgba = np.empty((height, width, 4), dtype=np.uint8)
        pbo.Download2D(vtk.VTK_UNSIGNED_CHAR, rgba, [width, height], 4, [0, 0])
        return rgba[::-1, :, :3].copy()

    def release(self) -> None:
        """Free the GL resources (the context must still exist)."""
        if self.size != (0, 0):
            self.texture.ReleaseGraphicsResources(self._window)
            self.fbo.ReleaseGraphicsResources(self._window)
        self.size = (0, 0)


@contextlib.contextmanager
def saved_framebuffers(render_window):
    """Save and restore the draw and read framebuffer bindings."""
    state = render_window.GetState()
    state.PushFramebufferBindings()
    try:
        yield state
    finally:
        state.PopFramebufferBindings()


def blit(state, source: RenderTarget, destination: RenderTarget, source_rect, destination_rect):
    """Copy a rectangle of colour between two targets on the GPU.

    Parameters
    ----------
    state : vtkOpenGLState
    source, destination : RenderTarget
    source_rect, destination_rect : tuple of int
        ``(x0, y0, width, height)`` in pixels, origin bottom-left.
    """
    # A scissor left by a renderer would clip the copy.
    state.vtkglDisable(GL_SCISSOR_TEST)
    source.fbo.Bind(GL_READ_FRAMEBUFFER)
    source.fbo.ActivateReadBuffer(0)
    destination.fbo.Bind(GL_DRAW_FRAMEBUFFER)
    destination.fbo.ActivateDrawBuffer(0)
    sx, sy, sw, sh = source_rect
    dx, dy, dw, dh = destination_rect
    vtk.vtkOpenGLFramebufferObject.Blit(
        (sx, sx + sw, sy, sy + sh),
        (dx, dx + dw, dy, dy + dh),
        GL_COLOR_BUFFER_BIT,
        GL_NEAREST,
    )

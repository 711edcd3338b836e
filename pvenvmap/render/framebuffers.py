"""OpenGL plumbing over VTK's framebuffer and texture objects.

Everything here runs inside the plotter's own GL context: capture renderers
are given the plotter's render window with ``SetRenderWindow`` (not added to
it), render into :class:`RenderTarget` framebuffers, and the colour
attachments are handed to actors as textures.  Nothing is read back to the
CPU unless :meth:`RenderTarget.read_rgb` is called.
"""

from __future__ import annotations

import contextlib
import ctypes
import functools
from typing import TYPE_CHECKING

import numpy as np

from . import vtk_classes as vtk

if TYPE_CHECKING:
    from numpy.typing import ArrayLike
    from vtkmodules.vtkRenderingCore import vtkRenderWindow


GL_FRAMEBUFFER = 0x8D40
GL_DRAW_FRAMEBUFFER = 0x8CA9
GL_SCISSOR_TEST = 0x0C11
GL_DEPTH_TEST = 0x0B71
GL_BLEND = 0x0BE2
GL_COLOR_BUFFER_BIT = 0x4000
GL_DEPTH_BUFFER_BIT = 0x0100


@functools.cache
def gl_function(name: str, restype=None, argtypes=()):
    """An OpenGL entry point VTK does not wrap, from the system's GL library (ctypes).

    Returns
    -------
    ctypes function or None
        ``None`` where no GL library (libOpenGL.so.0, libGL.so.1) has it.
    """
    for library in ("libOpenGL.so.0", "libGL.so.1"):
        try:
            function = getattr(ctypes.CDLL(library), name)
        except (OSError, AttributeError):
            continue
        function.restype = restype
        function.argtypes = list(argtypes)
        return function
    return None


GL_CW, GL_CCW = 0x0900, 0x0901


@contextlib.contextmanager
def mirrored_winding():
    """Front faces clockwise while a mirrored view draws.

    A reflection in the view matrix reverses every triangle's winding, and
    VTK's two-sided lighting reads ``gl_FrontFacing``; VTK itself never sets
    ``glFrontFace``, so it is set here and put back.
    """
    front_face = gl_function("glFrontFace", argtypes=(ctypes.c_uint,))
    if front_face is not None:
        front_face(GL_CW)
    try:
        yield
    finally:
        if front_face is not None:
            front_face(GL_CCW)


def gl_errors(render_window: vtkRenderWindow) -> list[int]:
    """Drain and return the OpenGL error codes pending in ``render_window``'s context.

    For tests and the soak benchmark: VTK's release builds do not check.
    """
    get_error = gl_function("glGetError", restype=ctypes.c_uint)
    if get_error is None:
        raise RuntimeError(
            "no OpenGL library to ask glGetError from (libOpenGL.so.0 or libGL.so.1)"
        )
    render_window.MakeCurrent()
    codes = []
    for _ in range(16):  # glGetError reports one error flag per call
        code = get_error()
        if code == 0:
            break
        codes.append(int(code))
    return codes


class RenderTarget:
    """A framebuffer with RGBA8 (or RGBA32F, or RG32F) colour textures and a depth buffer.

    The depth buffer has 32 bits, as the window's own framebuffer has: VTK's translucent
    pass copies the opaque depth with a blit into a texture it sizes from the bound
    framebuffer's depth bits, and a blit between depth formats that differ is a GL error
    (GL_INVALID_OPERATION) that leaves it without the opaque geometry's depth.

    Parameters
    ----------
    render_window : vtkOpenGLRenderWindow
        Window whose context owns the framebuffer.
    depth : bool, default: True
        Whether to attach a depth buffer.
    colours : int, default: 1
        How many colour attachments a draw writes (``gl_FragData[0]`` ...); ``texture``
        is the first's.
    floats : bool, default: False
        32-bit float channels (positions and directions), nearest-filtered, in place of
        8-bit colours.
    pairs : bool, default: False
        With ``floats``: one RG32F texture (two floats a texel), no depth.
    """

    def __init__(
        self,
        render_window: vtkRenderWindow,
        *,
        depth: bool = True,
        colours: int = 1,
        floats: bool = False,
        pairs: bool = False,
    ) -> None:
        if pairs and (not floats or depth or colours != 1):
            raise ValueError("pairs=True is one float colour texture without depth")
        self._window = render_window
        self._depth = depth
        self._colours = int(colours)
        self._floats = bool(floats)
        self._pairs = bool(pairs)
        self.fbo = vtk.vtkOpenGLFramebufferObject()
        self.fbo.SetContext(render_window)
        self.size = (0, 0)
        self.contents = None
        """What the target holds, as a key its writer sets after drawing into it (None:
        undefined, as after each allocation), for users that share one target."""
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
            if self.size == (0, 0) and self._pairs:
                # PopulateFramebuffer makes RGBA textures only
                texture = vtk.vtkTextureObject()
                texture.SetContext(self._window)
                texture.Create2D(width, height, 2, vtk.VTK_FLOAT, False)
                self.fbo.Bind()
                self.fbo.AddColorAttachment(0, texture)
                self.fbo.ActivateDrawBuffer(0)
            elif self.size == (0, 0):
                self.fbo.PopulateFramebuffer(
                    width,
                    height,
                    True,
                    self._colours,
                    vtk.VTK_FLOAT if self._floats else vtk.VTK_UNSIGNED_CHAR,
                    self._depth,
                    32,
                    0,
                    False,
                )
            else:
                self.fbo.Resize(width, height)
        finally:
            state.PopFramebufferBindings()
        self.size = (width, height)
        self.contents = None
        filtering = vtk.vtkTextureObject.Nearest if self._floats else vtk.vtkTextureObject.Linear
        for index in range(self._colours):
            tobj = self.fbo.GetColorAttachmentAsTextureObject(index)
            tobj.SetMinificationFilter(filtering)
            tobj.SetMagnificationFilter(filtering)
            tobj.SetWrapS(vtk.vtkTextureObject.ClampToEdge)
            tobj.SetWrapT(vtk.vtkTextureObject.ClampToEdge)
        self.texture.SetTextureObject(self.fbo.GetColorAttachmentAsTextureObject(0))
        self.texture.Modified()
        return True

    def clear(self, rgb: ArrayLike) -> None:
        """Fill the colour attachments with ``rgb`` (floats in [0, 1]), alpha 1, and the
        depth, if any, with the far plane (:func:`clear_bound`)."""
        with saved_framebuffers(self._window):
            self.bind_for_drawing()
            clear_bound(self._window, rgb, alpha=1.0)

    def bind_for_drawing(self) -> None:
        """Make this the draw and the read framebuffer (callers push/pop the bindings).

        Read too: VTK's translucent pass (order-independent transparency) copies the depth
        of the opaque geometry from the *read* framebuffer; left on the window's, a capture
        drew translucent actors through the opaque ones that hide them.
        """
        self.fbo.Bind(GL_FRAMEBUFFER)
        if self._colours == 1:
            self.fbo.ActivateDrawBuffer(0)
        else:
            self.fbo.ActivateDrawBuffers(self._colours)

    def exchange(self, other: RenderTarget) -> None:
        """Trade storage with ``other`` (the same size and formats): what this one held,
        ``other`` holds, and the reverse; each keeps its ``texture``, which now shows the
        other's colours.  A finished capture becomes the map shown without a copy."""
        if (self.size, self._depth, self._colours, self._floats, self._pairs) != (
            other.size,
            other._depth,
            other._colours,
            other._floats,
            other._pairs,
        ):
            raise ValueError("only targets of the same size and formats can trade storage")
        self.fbo, other.fbo = other.fbo, self.fbo
        self.contents, other.contents = other.contents, self.contents
        for target in (self, other):
            target.texture.SetTextureObject(target.fbo.GetColorAttachmentAsTextureObject(0))
            target.texture.Modified()

    def texture_object(self, index: int = 0):
        """The ``vtkTextureObject`` of colour attachment ``index`` (for :class:`QuadPass`)."""
        return self.fbo.GetColorAttachmentAsTextureObject(index)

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

    def read_depth(self) -> np.ndarray:
        """Copy the depth attachment to the CPU (for tests and images).

        Returns
        -------
        (height, width) float32
            Depth-buffer values in [0, 1]; row 0 is the top of the image.
        """
        width, height = self.size
        if width == 0 or not self._depth:
            raise RuntimeError("no depth has been rendered into this target")
        self._window.MakeCurrent()
        texture = self.fbo.GetDepthAttachmentAsTextureObject()
        pbo = texture.Download()
        if texture.GetVTKDataType() == vtk.VTK_FLOAT:
            depth = np.empty((height, width), dtype=np.float32)
            pbo.Download2D(vtk.VTK_FLOAT, depth, [width, height], 1, [0, 0])
        else:  # 32-bit fixed point (GL_DEPTH_COMPONENT32), as a shader samples it
            fixed = np.empty((height, width), dtype=np.uint32)
            pbo.Download2D(vtk.VTK_UNSIGNED_INT, fixed, [width, height], 1, [0, 0])
            depth = (fixed / float(2**32 - 1)).astype(np.float32)
        return depth[::-1].copy()

    def release(self) -> None:
        """Free the GL resources (the context must still exist)."""
        if self.size != (0, 0):
            self.texture.ReleaseGraphicsResources(self._window)
            self.fbo.ReleaseGraphicsResources(self._window)
        self.size = (0, 0)
        self.contents = None


def clear_bound(
    render_window: vtkRenderWindow, rgb: ArrayLike = (0.0, 0.0, 0.0), alpha: float = 0.0
) -> None:
    """Clear the bound framebuffer whole: its colour attachments to ``rgb`` and ``alpha``
    and its depth to the far plane.

    Whole, with no scissor: Mesa clears a scissored rectangle by drawing a quad, with a
    program llvmpipe compiles for each framebuffer format it meets (two JIT modules of a
    cold start's, a few milliseconds each), where a whole clear is a fill.
    """
    state = render_window.GetState()
    state.Push()
    try:
        state.vtkglDisable(GL_SCISSOR_TEST)
        state.vtkglColorMask(True, True, True, True)
        state.vtkglDepthMask(True)
        state.vtkglClearColor(*(float(c) for c in rgb), float(alpha))
        state.vtkglClearDepth(1.0)
        state.vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    finally:
        state.Pop()


@contextlib.contextmanager
def virtual_window(render_window: vtkRenderWindow, width: int, height: int):
    """Let renderers sharing ``render_window`` draw into a framebuffer of any size.

    VTK clamps a renderer's viewport to the window (to its current tile), so
    a renderer cannot address pixels past the window's own size.  The
    window's tile scale is raised until ``width`` x ``height`` fits (and its
    tile viewport reset to the whole window, as during a tiled screenshot it
    is not); both are restored on exit.

    Yields
    ------
    tuple of int
        The virtual window size that renderer viewports are fractions of.
    """
    actual = render_window.GetActualSize()
    scale = render_window.GetTileScale()
    viewport = render_window.GetTileViewport()
    render_window.SetTileScale(
        max(1, -(-int(width) // max(actual[0], 1))), max(1, -(-int(height) // max(actual[1], 1)))
    )
    render_window.SetTileViewport(0.0, 0.0, 1.0, 1.0)
    try:
        yield tuple(render_window.GetSize())
    finally:
        render_window.SetTileScale(*scale)
        render_window.SetTileViewport(*viewport)


@contextlib.contextmanager
def saved_framebuffers(render_window: vtkRenderWindow):
    """Save and restore the draw and read framebuffer bindings."""
    state = render_window.GetState()
    state.PushFramebufferBindings()
    try:
        yield state
    finally:
        state.PopFramebufferBindings()


_QUAD_VERTEX_SHADER = """//VTK::System::Dec
in vec4 vertexMC;
in vec2 tcoordMC;
out vec2 sourceCoord;
void main() { sourceCoord = tcoordMC; gl_Position = vertexMC; }
"""

_QUAD = [-1.0, -1.0, 0.0, 1.0, -1.0, 0.0, 1.0, 1.0, 0.0, -1.0, 1.0, 0.0]
_QUAD_TCOORDS = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0]


class QuadPass:
    """One quad drawn with a small fragment program over a rectangle of a target.

    The fragment program reads ``in vec2 sourceCoord`` (0 to 1 over the
    quad) and its textures: the search (:mod:`pvenvmap.methods.localized_deferred`), the
    GGX convolution (:mod:`pvenvmap.render.glossy`), the planar mirror's blur.

    Parameters
    ----------
    render_window : vtkOpenGLRenderWindow
    fragment_shader : str
    """

    def __init__(self, render_window: vtkRenderWindow, fragment_shader: str) -> None:
        self._window = render_window
        self._fragment_shader = fragment_shader
        self._program = None
        self._vao = vtk.vtkOpenGLVertexArrayObject()

    def draw(
        self,
        destination: RenderTarget,
        rect,
        texture,
        sampler: str,
        *,
        textures: dict | None = None,
        arrays: dict | None = None,
        clear: bool = False,
        **floats: float,
    ) -> None:
        """Draw into ``rect`` (``(x0, y0, width, height)`` px) of ``destination``, cleared
        whole first to transparent black with ``clear`` (for a program that discards).

        ``texture`` (a ``vtkTextureObject``) is bound to the uniform ``sampler``, and
        ``textures`` (sampler name to texture object) besides; ``arrays`` (name to a list
        of floats) are set as float-array uniforms, ``floats`` as float uniforms.
        """
        textures = {sampler: texture, **(textures or {})}
        state = self._window.GetState()
        cache = self._window.GetShaderCache()
        state.PushFramebufferBindings()
        state.Push()  # enables, viewport, scissor: VTK's renderers expect theirs back
        try:
            if clear:
                # before the program is readied: the state's Pop unbinds it
                destination.bind_for_drawing()
                clear_bound(self._window)
            if self._program is None:
                self._program = cache.ReadyShaderProgram(
                    _QUAD_VERTEX_SHADER, self._fragment_shader, ""
                )
            else:
                cache.ReadyShaderProgram(self._program)
            for cap in (GL_SCISSOR_TEST, GL_DEPTH_TEST, GL_BLEND):
                state.vtkglDisable(cap)
            destination.bind_for_drawing()
            state.vtkglViewport(*(int(v) for v in rect))
            for name, bound in textures.items():
                bound.Activate()
                self._program.SetUniformi(name, bound.GetTextureUnit())
            for name, value in floats.items():
                self._program.SetUniformf(name, float(value))
            for name, values in (arrays or {}).items():
                self._program.SetUniform1fv(name, len(values), [float(v) for v in values])
            vtk.vtkOpenGLRenderUtilities.RenderQuad(_QUAD, _QUAD_TCOORDS, self._program, self._vao)
            for bound in textures.values():
                bound.Deactivate()
        finally:
            state.Pop()
            state.PopFramebufferBindings()

    def release(self) -> None:
        """Free the vertex array (the program belongs to the window's cache)."""
        self._vao.ReleaseGraphicsResources()
        self._program = None

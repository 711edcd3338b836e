"""Stage 2: remap the atlas into a sphere map through the disc mesh."""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray

from ..geometry import spheremap
from . import vtk_classes as vtk
from .framebuffers import RenderTarget, saved_framebuffers, virtual_window

if TYPE_CHECKING:
    from numpy.typing import ArrayLike
    from vtkmodules.vtkRenderingCore import vtkRenderWindow


# The disc needs nothing of VTK's polydata shader (lighting, clipping planes,
# picking, coincident-topology offsets): a program that only samples the
# atlas draws the same pixels (tested) in less time (docs/performance.md,
# "Measured choices"; benchmarks/disc_pass.py).
# The disc's points are already in clip coordinates (the orthographic camera
# maps [-1, 1] to the target), so no matrix is applied.  ``tcoord`` and
# ``actortexture`` are the names VTK's mapper gives the texture coordinates
# and the actor's texture.
_DISC_VERTEX_SHADER = """//VTK::System::Dec
in vec4 vertexMC;
in vec2 tcoord;
out vec2 atlasCoord;
void main() { atlasCoord = tcoord; gl_Position = vec4(vertexMC.xy, 0.0, 1.0); }
"""

_DISC_FRAGMENT_SHADER = """//VTK::System::Dec
//VTK::Output::Dec
in vec2 atlasCoord;
uniform sampler2D actortexture;
void main() { gl_FragData[0] = vec4(texture(actortexture, atlasCoord).rgb, 1.0); }
"""


def disc_polydata(mesh: spheremap.DiscMesh) -> vtk.vtkPolyData:
    """A ``vtkPolyData`` of the disc mesh with its atlas texture coordinates."""
    poly = vtk.vtkPolyData()
    points = vtk.vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(mesh.points), deep=True))
    poly.SetPoints(points)
    offsets = numpy_to_vtkIdTypeArray(
        np.arange(0, 3 * len(mesh.triangles) + 1, 3, dtype=np.int64), deep=True
    )
    connectivity = numpy_to_vtkIdTypeArray(mesh.triangles.astype(np.int64).ravel(), deep=True)
    polys = vtk.vtkCellArray()
    polys.SetData(offsets, connectivity)
    poly.SetPolys(polys)
    tcoords = numpy_to_vtk(np.ascontiguousarray(mesh.tcoords), deep=True)
    tcoords.SetName("atlas")
    poly.GetPointData().SetTCoords(tcoords)
    return poly


@functools.lru_cache(maxsize=16)
def cached_disc(subdivisions: int, scale: float) -> tuple[spheremap.DiscMesh, vtk.vtkPolyData]:
    """The disc mesh and its polydata, shared by every remap in the process.

    Under ``resolution="auto"`` zooming changes the face size and with it
    the mesh; the cache makes zooming back and forth free.  Treat both as
    read-only.
    """
    mesh = spheremap.disc_mesh(subdivisions=subdivisions, scale=scale)
    return mesh, disc_polydata(mesh)


class DiscRemap:
    """Render the disc mesh orthographically into a sphere-map texture.

    Parameters
    ----------
    render_window : vtkOpenGLRenderWindow
    atlas : RenderTarget
        The capture's 2x3 atlas.
    """

    def __init__(self, render_window: vtkRenderWindow, atlas: RenderTarget) -> None:
        self._window = render_window
        self.target = RenderTarget(render_window, depth=False)
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetRenderWindow(render_window)
        self.renderer.SetBackgroundAlpha(1.0)
        self.renderer.AutomaticLightCreationOff()
        camera = self.renderer.GetActiveCamera()
        camera.ParallelProjectionOn()
        camera.SetPosition(0.0, 0.0, 1.0)
        camera.SetFocalPoint(0.0, 0.0, 0.0)
        camera.SetViewUp(0.0, 1.0, 0.0)
        camera.SetParallelScale(1.0)
        camera.SetClippingRange(0.5, 1.5)
        self.mapper = vtk.vtkPolyDataMapper()
        self.actor = vtk.vtkActor()
        self.actor.SetMapper(self.mapper)
        prop = self.actor.GetProperty()
        prop.LightingOff()
        prop.SetColor(1.0, 1.0, 1.0)
        self.actor.SetTexture(atlas.texture)
        # The atlas is RGBA, so VTK would count the disc as translucent and
        # draw it through order-independent translucency: extra framebuffers
        # and a compositing pass, for the same pixels (docs/performance.md,
        # "Measured choices").
        self.actor.ForceOpaqueOn()
        shader = self.actor.GetShaderProperty()
        shader.SetVertexShaderCode(_DISC_VERTEX_SHADER)
        shader.SetFragmentShaderCode(_DISC_FRAGMENT_SHADER)
        self.renderer.AddActor(self.actor)
        self._mesh_key = None
        self.mesh: spheremap.DiscMesh | None = None

    def set_source(self, atlas: RenderTarget) -> None:
        """Remap ``atlas`` (the capture's, or its GGX convolution) from now on."""
        if self.actor.GetTexture() is not atlas.texture:
            self.actor.SetTexture(atlas.texture)

    def set_mesh(self, subdivisions: int, scale: float) -> None:
        """Regenerate the disc mesh when its parameters change."""
        key = (subdivisions, round(scale, 12))
        if key == self._mesh_key:
            return
        self.mesh, polydata = cached_disc(*key)
        self.mapper.SetInputData(polydata)
        self._mesh_key = key

    def render(self, size: int, background: ArrayLike) -> None:
        """Draw the sphere map at ``size`` x ``size`` pixels (any size)."""
        self.target.ensure_size(size, size)
        self.renderer.SetBackground(*background)
        with saved_framebuffers(self._window), virtual_window(self._window, size, size) as virtual:
            self.renderer.SetViewport(0.0, 0.0, size / virtual[0], size / virtual[1])
            self.target.bind_for_drawing()
            self.renderer.Render()

    def release(self) -> None:
        """Free GL resources."""
        self.actor.ReleaseGraphicsResources(self._window)
        self.target.release()

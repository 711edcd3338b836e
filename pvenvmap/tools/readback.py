"""A straightforward CPU-readback pipeline, kept only as the benchmark's baseline.

It does what a first implementation would: render each face, read it to
the CPU, pack the atlas in numpy, upload it as a texture, render the disc,
read the sphere map back and upload it again for the reflector.  Same
renderers, same result; only the data's round trips differ from
:class:`pvenvmap.methods.spheremap.SphereMapMethod`.  Only ``pvenvmap bench``
registers it (:func:`register`), as ``method="readback"``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk

from ..geometry import cube, sizing
from ..methods import registry
from ..methods.base import CaptureJob
from ..methods.spheremap import SphereMapMethod
from ..render import vtk_classes as vtk
from ..render.framebuffers import RenderTarget, saved_framebuffers, virtual_window

if TYPE_CHECKING:
    from numpy.typing import ArrayLike
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer


def _texture_from_rgb(texture: vtk.vtkTexture, rgb_bottom_up: np.ndarray) -> None:
    height, width = rgb_bottom_up.shape[:2]
    image = vtk.vtkImageData()
    image.SetDimensions(width, height, 1)
    image.GetPointData().SetScalars(numpy_to_vtk(rgb_bottom_up.reshape(-1, 3), deep=True))
    texture.SetInputData(image)
    texture.Modified()


class ReadbackSphereMap(SphereMapMethod):
    """The sphere-map method with every texture round-tripped through the CPU."""

    name: ClassVar[str] = "readback"

    def __init__(self, renderer: vtkRenderer, actor: vtkActor, options) -> None:
        super().__init__(renderer, actor, options)
        self.cpu_atlas = vtk.vtkTexture()
        self.cpu_atlas.InterpolateOn()
        self.cpu_atlas.EdgeClampOn()
        self.cpu_map = vtk.vtkTexture()
        self.cpu_map.InterpolateOn()
        self.cpu_map.EdgeClampOn()
        self.remap.actor.SetTexture(self.cpu_atlas)
        self.face_target = RenderTarget(self.window)
        self._cpu_pixels: np.ndarray | None = None

    def map_texture(self):
        return self.cpu_map

    def prepare(self, background: ArrayLike) -> None:
        """The CPU map exists from its first upload; nothing to allocate."""

    def render_views(self, job: CaptureJob, views: list[int]) -> None:
        face_size = job.face_size
        scale = self.capture_scale(face_size)
        frames = self.frames(job.map_frame)
        capture = self.capture
        capture._sync(job.props, job.lights, job.background, job.environment)
        self.face_target.ensure_size(face_size, face_size)
        capture.face_size, capture.scale = face_size, scale
        atlas = self._cpu_pixels
        if atlas is None or atlas.shape[0] != 2 * face_size:
            atlas = np.zeros((2 * face_size, 3 * face_size, 3), dtype=np.uint8)
        angle = cube.view_angle_degrees(scale)
        for i in views:
            with saved_framebuffers(self.window), virtual_window(self.window, face_size, face_size):
                ren = capture.place_face_camera(i, frames[i], job.centroid, angle, job.clip)
                self.face_target.bind_for_drawing()
                ren.Render()
            face = self.face_target.read_rgb()[::-1]
            row, column = i // 3, i % 3
            atlas[
                row * face_size : (row + 1) * face_size,
                column * face_size : (column + 1) * face_size,
            ] = face
            capture.faces_rendered += 1
        self._cpu_pixels = atlas

    def finish(self, job: CaptureJob) -> None:
        _texture_from_rgb(self.cpu_atlas, self._cpu_pixels)
        size = sizing.map_size(job.face_size, screen_diameter=job.screen_diameter)
        subdivisions = sizing.disc_subdivisions(self.options.subdivisions, job.face_size, size)
        self.remap.set_mesh(subdivisions, self.capture.scale)
        self.remap.render(size, job.background)
        _texture_from_rgb(self.cpu_map, self.remap.target.read_rgb()[::-1])

    def release(self) -> None:
        super().release()
        self.face_target.release()


def register() -> type[ReadbackSphereMap]:
    """Make ``method="readback"`` available (idempotent)."""
    return registry.register(ReadbackSphereMap)

"""A straightforward CPU-readback pipeline, kept only as the benchmark's baseline.

It does what a first implementation would: render each face, read it to
the CPU, pack the atlas in numpy, upload it as a texture, render the disc,
read the sphere map back and upload it again for the reflector.  Same
renderers, same result; only the data's round trips differ from
:class:`pvenvmap.reflector.DynamicReflection`.
"""

from __future__ import annotations

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk

from . import _vtk as vtk
from . import cube, shaders
from .capture import clipping_range
from .gl import RenderTarget, saved_framebuffers, virtual_window
from .reflector import DynamicReflection


def _texture_from_rgb(texture: vtk.vtkTexture, rgb_bottom_up: np.ndarray) -> None:
    height, width = rgb_bottom_up.shape[:2]
    image = vtk.vtkImageData()
    image.SetDimensions(width, height, 1)
    image.GetPointData().SetScalars(numpy_to_vtk(rgb_bottom_up.reshape(-1, 3), deep=True))
    texture.SetInputData(image)
    texture.Modified()


class ReadbackReflection(DynamicReflection):
    """:class:`DynamicReflection` with every texture round-tripped through the CPU."""

    def __init__(self, renderer, actor, options) -> None:
        if not options.view_dependent:
            raise ValueError("the readback baseline implements the sphere-map methods only")
        super().__init__(renderer, actor, options)
        self.cpu_atlas = vtk.vtkTexture()
        self.cpu_atlas.InterpolateOn()
        self.cpu_atlas.EdgeClampOn()
        self.cpu_map = vtk.vtkTexture()
        self.cpu_map.InterpolateOn()
        self.cpu_map.EdgeClampOn()
        self.remap.actor.SetTexture(self.cpu_atlas)
        self.face_target = RenderTarget(self.window)
        actor.GetProperty().RemoveTexture(shaders.TEXTURE_NAME)
        actor.GetProperty().SetTexture(shaders.TEXTURE_NAME, self.cpu_map)

    def _render_faces(self, props, lights, face_size, faces) -> None:
        scale = cube.fov_scale(face_size) if self.options.seam_fix else 1.0
        centroid = self.centroid()
        frames = self._frames()
        capture = self.capture
        capture._sync(props, lights, self.renderer.GetBackground())
        self.face_target.ensure_size(face_size, face_size)
        capture.face_size, capture.scale = face_size, scale
        atlas = getattr(self, "_cpu_pixels", None)
        if atlas is None or atlas.shape[0] != 2 * face_size:
            atlas = np.zeros((2 * face_size, 3 * face_size, 3), dtype=np.uint8)
        clip = clipping_range(centroid, [p.GetBounds() for p in props], scale=scale)
        angle = cube.view_angle_degrees(scale)
        for i in faces:
            with saved_framebuffers(self.window), virtual_window(self.window, face_size, face_size):
                ren = capture.place_face_camera(i, frames[i], centroid, angle, clip)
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

    def _finish_capture(self, face_size: int) -> None:
        _texture_from_rgb(self.cpu_atlas, self._cpu_pixels)
        map_size = self.map_size(face_size)
        self.remap.set_mesh(self.options.subdivisions_for(face_size, map_size), self.capture.scale)
        self.remap.render(map_size, self.renderer.GetBackground())
        _texture_from_rgb(self.cpu_map, self.remap.target.read_rgb()[::-1])
        self._map_frame = self._pending_frame
        self.captures += 1

    def release(self) -> None:
        """Also free the face framebuffer the baseline reads back from."""
        super().release()
        self.face_target.release()

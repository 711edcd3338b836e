"""The main view's gradient background, drawn by the captures as a sky dome.

A capture renderer's background is one colour; PyVista's gradient background
(``plotter.set_background(bottom, top=...)``) is drawn in screen space and
would show in a mirror as its bottom colour alone (black, for a black-to-sky
gradient).  :class:`GradientDome` is a ``vtkSkybox`` (``Sphere`` projection)
textured with the gradient as a dome in the main camera's frame
(:mod:`pvenvmap.geometry.gradient_sky`), that only the captures draw.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pyvista as pv

from ..geometry import gradient_sky
from . import vtk_classes as vtk
from .actor_data import matrix_to_numpy

if TYPE_CHECKING:
    from vtkmodules.vtkRenderingCore import vtkRenderer


def _environment_rotation() -> np.ndarray:
    # The capture renderers keep VTK's default environment frame.
    matrix = vtk.vtkRenderer().GetEnvironmentRotationMatrix()
    return np.array([[matrix.GetElement(i, j) for j in range(3)] for i in range(3)])


def camera_up(renderer: vtkRenderer) -> np.ndarray:
    """The camera's view-up, made orthogonal to its direction of projection (unit, world)."""
    camera = renderer.GetActiveCamera()
    view = matrix_to_numpy(camera.GetViewTransformMatrix())
    return view[1, :3] / np.linalg.norm(view[1, :3])


def gradient_key(renderer: vtkRenderer) -> tuple:
    """What of the background a capture shows: its colour, or the gradient and its up."""
    if not renderer.GetGradientBackground():
        return (tuple(renderer.GetBackground()),)
    return (
        tuple(renderer.GetBackground()),
        tuple(renderer.GetBackground2()),
        tuple(np.round(camera_up(renderer), 9)),
    )


class GradientDome:
    """A skybox holding the main view's gradient background, for the captures."""

    def __init__(self) -> None:
        self.texture = vtk.vtkTexture()
        self.texture.InterpolateOn()
        self.texture.RepeatOn()  # longitude wraps
        self.texture.MipmapOff()
        self.actor = vtk.vtkSkybox()
        self.actor.SetProjectionToSphere()
        self.actor.SetTexture(self.texture)
        self._key = None
        self._rotation = _environment_rotation()

    def for_renderer(self, renderer: vtkRenderer):
        """The dome for ``renderer``'s gradient now, or ``None`` when it has none."""
        if not renderer.GetGradientBackground():
            return None
        key = gradient_key(renderer)
        if key != self._key:
            image = gradient_sky.lat_long_texture(
                renderer.GetBackground(), renderer.GetBackground2(), key[2], self._rotation
            )
            height, width, _ = image.shape
            data = pv.ImageData(dimensions=(width, height, 1))
            data.point_data["rgb"] = image.reshape(-1, 3)
            self.texture.SetInputData(data)
            self.texture.Modified()
            self._key = key
        return self.actor

    def release(self, window) -> None:
        """Free its GPU resources (the context must still exist)."""
        self.actor.ReleaseGraphicsResources(window)

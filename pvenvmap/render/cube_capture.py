"""Stage 1: render the scene into six cube faces packed in a 2x3 atlas.

Six ``vtkRenderer`` objects share the plotter's render window (and so its GL
context and the actors' GPU buffers) without being added to it.  Each renders
straight into its slot of the atlas framebuffer, its viewport set to the slot
(:func:`pvenvmap.render.framebuffers.virtual_window` lets a viewport reach past the window's
own size), so the faces are packed with no copy at all: a copy per face would
wait for the face to finish (docs/performance.md, "Measured choices").
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..geometry import cube
from . import vtk_classes as vtk
from .framebuffers import RenderTarget, clear_bound, saved_framebuffers, virtual_window

if TYPE_CHECKING:
    from collections.abc import Sequence

    from numpy.typing import ArrayLike
    from vtkmodules.vtkRenderingCore import vtkLight, vtkProp3D, vtkRenderer, vtkRenderWindow

    from ..geometry.cube import FaceFrame


def _is_capturable(prop: vtkProp3D) -> bool:
    # Screen-space props (text, scalar bars) and camera-bound axes would be
    # drawn into every face; they are not part of the world.
    if not isinstance(prop, vtk.vtkProp3D):
        return False
    return "Axes" not in prop.GetClassName()


def scene_props(renderer, exclude=()) -> list:
    """The visible world-space props of ``renderer`` other than ``exclude``."""
    excluded = {id(p) for p in exclude}
    props = renderer.GetViewProps()
    out = []
    for i in range(props.GetNumberOfItems()):
        prop = props.GetItemAsObject(i)
        if id(prop) in excluded or not prop.GetVisibility() or not _is_capturable(prop):
            continue
        out.append(prop)
    return out


def detach_props(renderer: vtkRenderer) -> None:
    """Take every prop out of a capture renderer without releasing its GPU data.

    ``vtkRenderer.RemoveViewProp`` (and ``RemoveAllViewProps``) also releases
    the prop's graphics resources, as if it left the window: for a prop the
    main view still draws, that frees its buffers and its textures (another
    reflector's map among them) from under it.
    """
    props = renderer.GetViewProps()
    for i in range(props.GetNumberOfItems()):
        props.GetItemAsObject(i).RemoveConsumer(renderer)
    props.RemoveAllItems()


def world_lights(renderer: vtkRenderer) -> list:
    """Copies of ``renderer``'s lights fixed in world space.

    Headlights and camera lights follow the main camera; in a capture they
    must stay where the main camera puts them, not follow the face cameras.
    """
    camera = renderer.GetActiveCamera()
    to_world = camera.GetCameraLightTransformMatrix()
    out = []
    lights = renderer.GetLights()
    for i in range(lights.GetNumberOfItems()):
        light = lights.GetItemAsObject(i)
        if not light.GetSwitch():
            continue
        copy = vtk.vtkLight()
        copy.DeepCopy(light)
        if light.LightTypeIsHeadlight():
            copy.SetPosition(camera.GetPosition())
            copy.SetFocalPoint(camera.GetFocalPoint())
        elif light.LightTypeIsCameraLight():
            copy.SetPosition(to_world.MultiplyPoint((*light.GetPosition(), 1.0))[:3])
            copy.SetFocalPoint(to_world.MultiplyPoint((*light.GetFocalPoint(), 1.0))[:3])
        copy.SetLightTypeToSceneLight()
        copy.SetTransformMatrix(None)
        out.append(copy)
    return out


def share_environment(main: vtkRenderer, capture: vtkRenderer) -> None:
    """Give a capture renderer the main renderer's environment.

    Its rotation, so that a skybox turns as in the main view; and its image-based lighting
    (``set_environment_texture``), so that a PBR actor in the environment is lit as the
    main view lights it.  The prefiltered textures are the main renderer's own objects:
    VTK computes them once, where each renderer's own would compute them again (seconds on
    a software GL).
    """
    capture.SetEnvironmentRotationMatrix(main.GetEnvironmentRotationMatrix())
    texture = main.GetEnvironmentTexture()
    lit = texture is not None and bool(main.GetUseImageBasedLighting())
    if lit:
        if capture.GetEnvironmentTexture() is not texture:
            capture.SetEnvironmentTexture(texture)
        capture.SetEnvMapPrefiltered(main.GetEnvMapPrefiltered())
        capture.SetEnvMapIrradiance(main.GetEnvMapIrradiance())
        capture.SetEnvMapLookupTable(main.GetEnvMapLookupTable())
        capture.SetUseSphericalHarmonics(main.GetUseSphericalHarmonics())
    capture.SetUseImageBasedLighting(lit)


def _bounds(prop: vtkProp3D) -> tuple:
    """A prop's bounds, not finite where it has none (a skybox: in every face)."""
    bounds = prop.GetBounds()
    return (np.nan,) * 6 if bounds is None else tuple(bounds)


class CubeCapture:
    """Six face renderers and the 2x3 atlas they fill.

    Parameters
    ----------
    render_window : vtkOpenGLRenderWindow
        The plotter's window.
    """

    def __init__(self, render_window: vtkRenderWindow) -> None:
        self._window = render_window
        self.renderers = []
        for _ in cube.FACE_NAMES:
            ren = vtk.vtkRenderer()
            ren.SetRenderWindow(render_window)
            ren.SetBackgroundAlpha(1.0)
            ren.AutomaticLightCreationOff()
            ren.SetUseDepthPeeling(False)
            self.renderers.append(ren)
        self.atlas = RenderTarget(render_window)  # with depth: faces render into it
        self.face_size = 0
        self.scale = 1.0
        self._props: list = []
        self.faces_rendered = 0  # faces captured, drawn or not
        self.faces_empty = 0  # of those, left the background: nothing reached them

    def _sync(
        self,
        props: Sequence[vtkProp3D],
        lights: Sequence[vtkLight],
        background: ArrayLike,
        environment,
    ) -> None:
        if [id(p) for p in props] != [id(p) for p in self._props]:
            for ren in self.renderers:
                detach_props(ren)
                for prop in props:
                    ren.AddViewProp(prop)
            self._props = list(props)
        for ren in self.renderers:
            ren.RemoveAllLights()
            for light in lights:
                ren.AddLight(light)
            ren.SetBackground(*background)
            if environment is not None:
                share_environment(environment, ren)

    def capture(
        self,
        *,
        props: Sequence[vtkProp3D],
        lights: Sequence[vtkLight],
        background: ArrayLike,
        centroid: ArrayLike,
        frames: Sequence[FaceFrame],
        face_size: int,
        scale: float,
        clip: ArrayLike,
        faces: ArrayLike | None = None,
        before_face=None,
        environment=None,
    ) -> None:
        """Render faces into the atlas.

        Parameters
        ----------
        props : list of vtkProp3D
            What the faces show (the reflector already left out).
        lights : list of vtkLight
            World-space lights (:func:`world_lights`).
        background : (3,) float
        centroid : (3,) float
        frames : tuple of FaceFrame
            World-space face orientations (:func:`pvenvmap.geometry.cube.face_frames`).
        face_size : int
            Face edge in pixels (any size: not limited by the window).
        scale : float
            ``tan(fov / 2)`` of each face (:func:`pvenvmap.geometry.cube.fov_scale`).
        clip : (2,) float
            Near and far planes.
        faces : iterable of int, optional
            Which faces to render (default all six).
        before_face : callable, optional
            Called with each face's eye-to-world rotation (columns right, up,
            back), the capture position and ``half_angle``, the half-angle of a cone
            about the face's axis that holds its frustum
            (:func:`~pvenvmap.geometry.cube.face_half_angle`), before it renders, so that
            other reflectors in view can orient their own lookups to the face camera.
        environment : vtkRenderer, optional
            The main renderer, whose environment the faces share (:func:`share_environment`).
        """
        self._sync(props, lights, background, environment)
        width, height = cube.ATLAS_COLUMNS * face_size, cube.ATLAS_ROWS * face_size
        self.atlas.ensure_size(width, height)
        self.face_size, self.scale = face_size, scale
        angle = cube.view_angle_degrees(scale)
        centroid = np.asarray(centroid, dtype=float)
        indices = list(range(len(frames)) if faces is None else faces)
        half_angle = cube.face_half_angle(scale)
        # All six cleared at once (a fill), each face's scissored clear left out: Mesa draws
        # a scissored clear as a quad, another program for llvmpipe to compile.  A face
        # updated alone (time slicing) clears its own square, keeping the others'.
        whole = len(set(indices)) == len(frames) == cube.ATLAS_COLUMNS * cube.ATLAS_ROWS
        # A face that no prop can show in is the background the whole clear left
        # (sixteen mirrors' layers behind near objects: a third of their faces).
        shown = cube.faces_meet_boxes(centroid, frames, scale, [_bounds(p) for p in props])
        with saved_framebuffers(self._window), virtual_window(self._window, width, height):
            self.atlas.bind_for_drawing()
            if whole:
                clear_bound(self._window, background, alpha=1.0)
            for i in indices:
                frame = frames[i]
                if whole and not shown[i].any():
                    self.faces_rendered += 1
                    self.faces_empty += 1
                    continue
                column, row = i % cube.ATLAS_COLUMNS, i // cube.ATLAS_COLUMNS
                ren = self.place_face_camera(
                    i, frame, centroid, angle, clip, origin=(column * face_size, row * face_size)
                )
                if before_face is not None:
                    before_face(
                        np.column_stack([frame.right, frame.up, -frame.forward]),
                        centroid,
                        half_angle=half_angle,
                    )
                ren.SetErase(not whole)
                ren.Render()
                self.faces_rendered += 1

    @property
    def props(self) -> list:
        """What the faces drew last."""
        return list(self._props)

    def place_face_camera(self, index: int, frame, centroid, angle: float, clip, *, origin=(0, 0)):
        """Aim face renderer ``index`` along ``frame``; return the renderer.

        Its viewport is the ``face_size`` square at pixel ``origin`` of the
        framebuffer being drawn (inside :func:`pvenvmap.render.framebuffers.virtual_window`).
        """
        width, height = self._window.GetSize()
        x, y = origin
        ren = self.renderers[index]
        ren.SetViewport(
            x / width, y / height, (x + self.face_size) / width, (y + self.face_size) / height
        )
        camera = ren.GetActiveCamera()
        camera.SetPosition(*centroid)
        camera.SetFocalPoint(*(np.asarray(centroid) + frame.forward))
        camera.SetViewUp(*frame.up)
        camera.SetViewAngle(angle)
        camera.SetClippingRange(*clip)
        # VTK re-sends a program's camera and light uniforms only once the camera's MTime
        # passes the time they were last set: a face camera placed where it stood before,
        # after the programs were drawn by other cameras (a time-sliced update's faces on
        # other frames), drew with their uniforms (a face lit as another; measured: 576 of
        # 76,800 pixels of a mirror wrong after a sliced drag, for good).
        camera.Modified()
        return ren

    def release(self) -> None:
        """Drop props and free GL resources."""
        for ren in self.renderers:
            detach_props(ren)
            ren.RemoveAllLights()
        self._props = []
        self.atlas.release()

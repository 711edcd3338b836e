"""Stage 1: render the scene into six cube faces packed in a 2x3 atlas.

Six ``vtkRenderer`` objects share the plotter's render window (and so its GL
context and the actors' GPU buffers) without being added to it.  Each face is
rendered into its own square framebuffer; once all are drawn they are
copied into their slots of the atlas by drawing quads, all on the GPU
(:class:`pvenvmap.gl.QuadCopier`: on llvmpipe a blit waits for the faces to
finish; blitting each face as soon as it was drawn cost 0.64 ms a face at
64 px).
"""

from __future__ import annotations

import numpy as np

from . import _vtk as vtk
from . import cube
from .gl import QuadCopier, RenderTarget, saved_framebuffers


def _is_capturable(prop) -> bool:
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


def world_lights(renderer) -> list:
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


def clipping_range(centroid, bounds_list, *, scale: float = 1.0, floor_ratio: float = 1e-5):
    """Near and far planes that keep every bounded prop in view.

    Parameters
    ----------
    centroid : (3,) float
        Capture position.
    bounds_list : list of (6,) float
        VTK bounds of the props to be captured.
    scale : float, default: 1.0
        ``tan(fov / 2)`` of the faces.  A point at distance ``D`` inside a
        face's frustum has depth at least ``D / sqrt(1 + 2 scale**2)`` (it can
        sit in the frustum's corner), so that is where the near plane goes.
    floor_ratio : float, default: 1e-5
        Smallest near / far ratio, for depth precision.

    Returns
    -------
    tuple of float
        ``(near, far)``; ``(1e-3, 1.0)`` when there is nothing to see.
    """
    c = np.asarray(centroid, dtype=float)
    b = np.asarray(list(bounds_list), dtype=float).reshape(-1, 6)
    lo, hi = b[:, 0::2], b[:, 1::2]
    valid = np.all(np.isfinite(b), axis=1) & np.all(lo <= hi, axis=1)
    lo, hi = lo[valid], hi[valid]
    farthest = 0.0
    if len(lo):
        # the farthest corner of a box is, per axis, the bound farther from c
        corner = np.where(np.abs(lo - c) > np.abs(hi - c), lo, hi)
        farthest = float(np.max(np.linalg.norm(corner - c, axis=1)))
        nearest = float(np.min(np.linalg.norm(np.clip(c, lo, hi) - c, axis=1)))
    if farthest == 0.0:
        return 1e-3, 1.0
    far = farthest * 1.01
    near = max(0.99 * nearest / np.sqrt(1.0 + 2.0 * scale**2), far * floor_ratio)
    return near, far


class CubeCapture:
    """Six face renderers and the 2x3 atlas they fill.

    Parameters
    ----------
    render_window : vtkOpenGLRenderWindow
        The plotter's window.
    """

    def __init__(self, render_window) -> None:
        self._window = render_window
        self.renderers = []
        for _ in cube.FACE_NAMES:
            ren = vtk.vtkRenderer()
            ren.SetRenderWindow(render_window)
            ren.SetBackgroundAlpha(1.0)
            ren.AutomaticLightCreationOff()
            ren.SetUseDepthPeeling(False)
            self.renderers.append(ren)
        self.faces = [RenderTarget(render_window) for _ in cube.FACE_NAMES]
        self.atlas = RenderTarget(render_window, depth=False)
        self.copier = QuadCopier(render_window)
        self.face_size = 0
        self.scale = 1.0
        self._props: list = []
        self.faces_rendered = 0

    def _sync(self, props, lights, background) -> None:
        if [id(p) for p in props] != [id(p) for p in self._props]:
            for ren in self.renderers:
                ren.RemoveAllViewProps()
                for prop in props:
                    ren.AddViewProp(prop)
            self._props = list(props)
        for ren in self.renderers:
            ren.RemoveAllLights()
            for light in lights:
                ren.AddLight(light)
            ren.SetBackground(*background)

    def capture(
        self,
        *,
        props,
        lights,
        background,
        centroid,
        frames,
        face_size: int,
        scale: float,
        clip,
        faces=None,
        before_face=None,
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
            World-space face orientations (:func:`pvenvmap.cube.face_frames`).
        face_size : int
            Face edge in pixels; at most the window's smaller side.
        scale : float
            ``tan(fov / 2)`` of each face (:func:`pvenvmap.cube.fov_scale`).
        clip : (2,) float
            Near and far planes.
        faces : iterable of int, optional
            Which faces to render (default all six).
        before_face : callable, optional
            Called with each face's eye-to-world rotation (columns right, up,
            back) before it renders, so that other reflectors in view can
            orient their own lookups to the face camera.
        """
        width, height = self._window.GetSize()
        if face_size > min(width, height):
            raise ValueError(
                f"face size {face_size} exceeds the render window's smaller side "
                f"({min(width, height)} px)"
            )
        self._sync(props, lights, background)
        for target in self.faces:
            target.ensure_size(face_size, face_size)
        self.atlas.ensure_size(cube.ATLAS_COLUMNS * face_size, cube.ATLAS_ROWS * face_size)
        self.face_size, self.scale = face_size, scale
        angle = cube.view_angle_degrees(scale)
        centroid = np.asarray(centroid, dtype=float)
        indices = list(range(len(frames)) if faces is None else faces)
        with saved_framebuffers(self._window):
            for i in indices:
                frame = frames[i]
                ren = self.place_face_camera(i, frame, centroid, angle, clip)
                if before_face is not None:
                    before_face(np.column_stack([frame.right, frame.up, -frame.forward]))
                self.faces[i].bind_for_drawing()
                ren.Render()
                self.faces_rendered += 1
            for i in indices:
                column, row = i % cube.ATLAS_COLUMNS, i // cube.ATLAS_COLUMNS
                self.copier.copy(
                    self.faces[i],
                    self.atlas,
                    (column * face_size, row * face_size, face_size, face_size),
                )

    def place_face_camera(self, index: int, frame, centroid, angle: float, clip):
        """Aim face renderer ``index`` along ``frame``; return the renderer."""
        width, height = self._window.GetSize()
        ren = self.renderers[index]
        ren.SetViewport(0.0, 0.0, self.face_size / width, self.face_size / height)
        camera = ren.GetActiveCamera()
        camera.SetPosition(*centroid)
        camera.SetFocalPoint(*(np.asarray(centroid) + frame.forward))
        camera.SetViewUp(*frame.up)
        camera.SetViewAngle(angle)
        camera.SetClippingRange(*clip)
        return ren

    def release(self) -> None:
        """Drop props and free GL resources."""
        for ren in self.renderers:
            ren.RemoveAllViewProps()
            ren.RemoveAllLights()
        self._props = []
        for target in self.faces:
            target.release()
        self.atlas.release()
        self.copier.release()

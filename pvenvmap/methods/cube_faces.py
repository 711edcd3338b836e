"""The part every environment-map method shares: six faces from the reflector's centre."""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ..geometry import cube
from ..render.cube_capture import CubeCapture
from .base import CaptureJob, Method

if TYPE_CHECKING:
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer

    from ..options import ReflectionOptions
    from ..render.framebuffers import RenderTarget


class CubeFacesMethod(Method):
    """A method whose capture is the six cube faces packed in the 2x3 atlas.

    Subclasses say how the faces are oriented (:meth:`frames`) and what a
    complete atlas becomes (:meth:`finish`).
    """

    views: ClassVar[int] = 6

    seam_margin: ClassVar[bool] = True
    """Whether ``seam_fix`` widens the faces (a method whose lookup does not
    compensate for the margin sets this to ``False``)."""

    def __init__(self, renderer: vtkRenderer, actor: vtkActor, options: ReflectionOptions) -> None:
        super().__init__(renderer, actor, options)
        self.capture = CubeCapture(self.window)

    def frames(self, map_frame: np.ndarray) -> tuple[cube.FaceFrame, ...]:
        """World-space face orientations for a map captured in ``map_frame``."""
        return cube.face_frames(map_frame)

    def capture_scale(self, face_size: int) -> float:
        widen = self.options.seam_fix and self.seam_margin
        return cube.fov_scale(face_size) if widen else 1.0

    def resized(self, face_size: int) -> bool:
        return self.capture.face_size not in (0, face_size)

    def render_views(self, job: CaptureJob, views: list[int]) -> None:
        self.capture.capture(
            props=job.props,
            lights=job.lights,
            background=job.background,
            centroid=job.centroid,
            frames=self.frames(job.map_frame),
            face_size=job.face_size,
            scale=self.capture_scale(job.face_size),
            clip=job.clip,
            faces=views,
            before_face=job.before_view,
            environment=job.environment,
        )

    @property
    def finished_atlas(self) -> RenderTarget:
        """The atlas of the last finished capture, its colours and depth."""
        return self.capture.atlas

    def images(self) -> dict[str, np.ndarray]:
        if self.capture.atlas.size == (0, 0):
            return {}
        return {"atlas": self.finished_atlas.read_rgb()}

    @property
    def face_size(self) -> int:
        return self.capture.face_size

    @property
    def views_rendered(self) -> int:
        return self.capture.faces_rendered

    @property
    def drawn_props(self) -> list:
        return self.capture.props

    def release(self) -> None:
        self.capture.release()

"""What a reflection method is: the interface :class:`~pvenvmap.DynamicReflection` calls.

A method owns what is its own: its GL resources, its shader code and
uniforms, what it captures, whether its map depends on the camera's
orientation, and how it finishes an update.  The reflection around it owns
what every method shares (when to update, time slicing, sizing, warnings)
and never asks which method it holds.

A capture is split into *views* (a cube-face method has six, one per face)
so that time slicing can spread an update over several frames; a method
renders the views it is asked for and finishes once all are done.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

if TYPE_CHECKING:
    from vtkmodules.vtkCommonDataModel import vtkDataSet
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer


if TYPE_CHECKING:
    from ..options import ReflectionOptions


@dataclasses.dataclass(frozen=True)
class CaptureJob:
    """Everything one update of a map is made from.

    Attributes
    ----------
    props : list of vtkProp3D
        What the capture draws (the reflector left out, heavy actors as
        proxies).
    lights : list of vtkLight
        The scene's lights fixed in world space.
    background : (3,) float
    centroid : (3,) float
        The capture position: the reflector's centre (world).
    face_size : int
        Capture resolution (pixels along a face's edge).
    clip : (2,) float
        Near and far planes for the capture cameras.
    boxes : (k, 6) float
        World bounds ``(xmin, xmax, ...)`` of boxes that hold every prop the capture draws
        (:func:`pvenvmap.geometry.sizing.captured_boxes`); none where no prop has bounds.
    map_frame : (3, 3) float
        Eye-to-world rotation the map is captured in: the main camera's for a
        view-dependent method, the identity otherwise.
    screen_diameter : float
        The reflector's diameter on screen (pixels; ``inf`` from inside).
    concave : bool
        Whether the reflector sees itself (its shape check's verdict).
    centre_enclosed : bool
        Whether the reflector's surface shuts its centre in (the same check's; a
        closed body seen from inside).
    before_view : callable or None
        Called with each capture camera's eye-to-world rotation and world
        position before it renders (other reflectors in view turn their
        lookups to it), and, as ``half_angle``, the half-angle (radians) of a cone
        about the camera's axis that holds its frustum where one is known: only
        the reflectors that reach into it can be drawn.
    environment : vtkRenderer or None
        The main renderer, whose environment the capture renderers share
        (:func:`pvenvmap.render.cube_capture.share_environment`).
    geometry_key : tuple or None
        What the capture's depths depend on (the props' placement, data and what is
        drawn of them, the centre, the face size and frame; not the lights): two
        captures with equal keys hold the same depths, so what is derived from
        depths alone (localized's hits, its shell layer) is kept.  None where the map's views
        were not all captured for one key.
    """

    props: Sequence[Any]
    lights: Sequence[Any]
    background: tuple[float, float, float]
    centroid: np.ndarray
    face_size: int
    clip: tuple[float, float]
    map_frame: np.ndarray
    screen_diameter: float
    concave: bool = False
    centre_enclosed: bool = False
    before_view: Callable[..., None] | None = None
    environment: Any = None
    geometry_key: tuple | None = None
    boxes: np.ndarray | None = None


class Method:
    """Base class of the reflection methods.

    Subclasses set the class attributes, implement the methods that raise
    ``NotImplementedError``, and register with
    :func:`pvenvmap.methods.register`.

    Parameters
    ----------
    renderer : vtkRenderer
        The renderer the reflector is drawn in.
    actor : vtkActor
        The reflector.
    options : ReflectionOptions
    """

    name: ClassVar[str] = ""
    """The ``method=`` value that selects it."""

    view_dependent: ClassVar[bool] = False
    """Whether the map must be recaptured when the camera turns."""

    kept_while_turning: ClassVar[bool] = True
    """Whether the map stays usable, if less exact, while the camera turns: a view-dependent
    map captured for one camera and looked up from another through the map-frame rotation.
    Interactive frames then keep it until the still frame (:mod:`pvenvmap.interaction`)."""

    live: ClassVar[bool] = True
    """``False`` for a method captured once and then only on request."""

    views: ClassVar[int] = 6
    """How many parts a capture has (the unit of time slicing)."""

    parallax: ClassVar[bool] = False
    """Whether the method follows each reflected ray from the surface point (the true
    mirror, parallax included) rather than from the capture point (an environment map)."""

    flat_only: ClassVar[bool] = False
    """Whether the method draws flat reflectors only (:meth:`check` refuses others)."""

    exact_for: ClassVar[frozenset[str]] = frozenset()
    """Accuracy-warning causes this method gets right (``"near"``, ``"concave"``):
    no warning is given for them."""

    @property
    def face_size_cap(self) -> int:
        """The largest face the map needs (a rough material's blur needs fewer texels)."""
        return 1 << 30

    @property
    def map_key(self) -> tuple:
        """What besides the scene the map depends on (a rough material's roughness)."""
        return ()

    def __init__(self, renderer: vtkRenderer, actor: vtkActor, options: ReflectionOptions) -> None:
        self.renderer = renderer
        self.actor = actor
        self.options = options
        self.window = renderer.GetRenderWindow()
        self.scene_lights: Sequence[Any] = []  # the frame's world lights (set each frame)
        self.map_frame = np.eye(3)  # the frame the map shown now was captured in

    @classmethod
    def check(cls, actor: vtkActor, data: vtkDataSet, options: ReflectionOptions) -> None:
        """Raise if this method cannot draw ``actor`` (before anything is made).

        Parameters
        ----------
        actor : vtkActor
        data : vtkDataSet
            What the actor's mapper draws now.
        options : ReflectionOptions
        """

    def install(self, data: vtkDataSet) -> None:
        """Set the reflector up to show the map (shaders, textures, properties)."""

    def update_shading(self, data: vtkDataSet) -> None:
        """Per frame: adapt the shading to the actor's current state."""

    def view_key(self, renderer: vtkRenderer, eye_to_world: np.ndarray) -> bytes:
        """What of the main view the map depends on, as bytes for the change key.

        The default: the camera's orientation for a view-dependent method,
        nothing otherwise (an environment map is a function of direction).
        """
        return np.round(eye_to_world, 9).tobytes() if self.view_dependent else b""

    def prepare(self, background: Sequence[float]) -> None:
        """Give the map storage before anything can draw it."""

    def capture_scale(self, face_size: int) -> float:
        """``tan(fov / 2)`` of the capture cameras at ``face_size``."""
        return 1.0

    def render_views(self, job: CaptureJob, views: list[int]) -> None:
        """Render these views of a capture."""
        raise NotImplementedError

    def finish(self, job: CaptureJob) -> None:
        """Turn a complete capture into the map the reflector shows."""
        raise NotImplementedError

    def resized(self, face_size: int) -> bool:
        """Whether a capture at ``face_size`` invalidates the views already made."""
        return False

    def face_view(
        self, eye_to_map: np.ndarray, *, parallel: bool, eye_position: np.ndarray
    ) -> None:
        """Orient the lookup for a camera: ``eye_to_map`` takes its eye space to the map's;
        ``eye_position`` is where it stands (world)."""

    def main_view(self, *, still: bool, interactive: bool) -> None:
        """Called just before the main view draws the frame, after every update and every
        capture of the renderer's reflections; ``still``: none of them captured anything;
        ``interactive``: an interaction is under way (:func:`pvenvmap.interaction.interactive`)."""

    def before_other_view(self) -> None:
        """Called before another reflection's capture draws this reflector."""

    def images(self) -> dict[str, np.ndarray]:
        """What the method's stages hold now, as ``(h, w, 3)`` uint8 images (row 0 at the top)."""
        return {}

    @property
    def face_size(self) -> int:
        """Resolution of the last capture (0 before the first)."""
        return 0

    @property
    def views_rendered(self) -> int:
        """Views rendered since the method was made."""
        return 0

    @property
    def drawn_props(self) -> list:
        """What the capture draws in place of the scene's props (proxies included)."""
        return []

    def release(self) -> None:
        """Undo everything :meth:`install` did and free GL resources."""

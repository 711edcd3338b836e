"""A closed reflector's back faces left undrawn in the reflector's own passes.

A software rasterizer sets up every triangle it is given, and a reflector of a million
triangles is drawn twice a frame (its rays for the search, then the main view).  Seen
from outside, a closed surface whose faces are wound consistently hides each face turned
away from the camera behind one turned towards it, so culling the back faces changes no
pixel and drops half of what is set up.  :class:`FaceCulling` culls them where that is
known to hold: the last shape check found the surface closed and consistently wound
(:mod:`pvenvmap.diagnostics`), its faces wind the way they did then or all the other way
(:class:`pvenvmap.geometry.shape.WindingSample`: a deformation that turns it inside out,
or a mirroring matrix, is seen), the camera and its near plane are outside its bounds, it
is opaque, drawn as a surface, not clipped, and no render pass (shadows, SSAO) draws it
from elsewhere.

VTK culls through the actor's property, which is the user's, and whose modification time
keys VTK's shaders and the other reflectors' captures.  So the culling is set on the GL
state around the mapper's own draw instead: on at the ``UpdateShaderEvent`` VTK's
polygon mapper sends just before it draws, off at the ``ProgressEvent`` that ends its
draw, and only while armed: from just before the main view (whose first draw of the
reflector is the screen cache's rays, with the main camera) to the end of the main
renderer's render.  Captures from other centres, and the reflector's own self layer,
draw it whole.

The same hook draws the objects near a ``localized`` reflector with their front faces
culled for its shell layer (:func:`front_faces_culled`): their own mapper and program, so
that the layer compiles nothing the scene's capture did not.
"""

from __future__ import annotations

import contextlib
import functools
import weakref
from typing import TYPE_CHECKING

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from . import vtk_classes as vtk
from .actor_data import composite_matrix, mapper_input, matrix_to_numpy
from .cube_capture import detach_props
from .framebuffers import RenderTarget, saved_framebuffers

if TYPE_CHECKING:
    from vtkmodules.vtkRenderingCore import vtkActor, vtkMapper, vtkRenderer

    from ..diagnostics import SceneChecks

GL_CULL_FACE = 0x0B44
GL_FRONT = 0x0404
GL_BACK = 0x0405


def drawing_mapper(actor: vtkActor) -> vtkMapper | None:
    """The OpenGL polygon mapper that draws ``actor``: its own mapper, or the one a
    ``vtkDataSetMapper`` hands its polygons to (made at its first render; None before,
    and for a composite mapper)."""
    mapper = actor.GetMapper()
    if mapper is not None and mapper.IsA("vtkDataSetMapper"):
        mapper = mapper.GetPolyDataMapper()
    if mapper is None or not mapper.IsA("vtkOpenGLPolyDataMapper"):
        return None
    if mapper.IsA("vtkCompositePolyDataMapper"):
        return None
    return mapper


@contextlib.contextmanager
def front_faces_culled(actors, render_window):
    """Draw ``actors`` with their front faces culled while the block runs, whatever their
    properties say: seen from outside, a closed surface then shows its far side.

    Set on the GL state around each draw of their polygon mappers, as :class:`FaceCulling`
    does, after any other observer of the draw (another reflector's own culling); an actor
    whose polygon mapper is not made yet, or is composite, is drawn whole.

    Parameters
    ----------
    actors : list of vtkActor
    render_window : vtkOpenGLRenderWindow
        The window whose GL state they draw with.
    """
    state = render_window.GetState()

    def cull(*_event) -> None:
        state.vtkglCullFace(GL_FRONT)
        state.vtkglEnable(GL_CULL_FACE)

    def restore(*_event) -> None:
        state.vtkglDisable(GL_CULL_FACE)

    watched: dict[str, tuple] = {}
    for actor in actors:
        mapper = drawing_mapper(actor)
        if mapper is not None and mapper.__this__ not in watched:
            watched[mapper.__this__] = (
                mapper,
                mapper.AddObserver("UpdateShaderEvent", cull, -1.0),
                mapper.AddObserver("ProgressEvent", restore, -1.0),
            )
    try:
        yield
    finally:
        for mapper, *tags in watched.values():
            for tag in tags:
                mapper.RemoveObserver(tag)


class FaceCulling:
    """Culls ``actor``'s back faces while armed, where it changes no pixel.

    Parameters
    ----------
    actor : vtkActor
        The reflector.
    renderer : vtkRenderer
        Its renderer: the end of its render disarms.
    """

    def __init__(self, actor: vtkActor, renderer: vtkRenderer) -> None:
        self.actor = actor
        self.renderer = renderer
        self.face: int | None = None
        """The GL face culled while armed (``GL_BACK``, or ``GL_FRONT`` for a surface
        wound inwards); None: nothing."""
        self.culled_draws = 0
        """Draws of the reflector with a face culled, so far."""
        self._decided: int | None = None  # the last decision, and its key
        self._decided_for: tuple | None = None
        self._mapper = None
        self._tags: tuple[int, int] = (0, 0)
        self._enabled = False
        self._state = None
        self.pending = False  # arm() left a mapper not made yet to the frame's first draw
        # the observers hold a weak reference: they must not keep this alive
        self._end_tag = renderer.AddObserver(
            "EndEvent", functools.partial(_forward, weakref.ref(self), "disarm")
        )

    def arm(self, checks: SceneChecks, *, prime: bool = True) -> None:
        """Decide, for the frame about to be drawn, which faces to cull (``checks``: the
        reflector's last shape check), and cull them in its draws until it ends.

        A ``vtkDataSetMapper`` makes the polygon mapper it draws with at its first draw;
        without ``prime`` one not made yet is left to that draw, and :attr:`pending` says
        so (arm again after it), else it is made now (:meth:`_made_drawing_mapper`).
        """
        self.face = None
        self.pending = False
        # What the decision reads, by modification time: a frame where none of it changed
        # (an idle one) reuses it (deciding costs about 0.4 ms a reflector)
        key = self._decision_key(checks)
        if key != self._decided_for:
            self._decided, self._decided_for = self._face_to_cull(checks), key
        face = self._decided
        if face is None:
            return
        mapper = drawing_mapper(self.actor)
        if mapper is None and not prime:
            self.pending = True
            return
        mapper = mapper or self._made_drawing_mapper()
        if mapper is None:
            return
        if mapper is not self._mapper:
            self._watch(mapper)
        self._state = self.renderer.GetRenderWindow().GetState()
        self.face = face

    def _made_drawing_mapper(self) -> vtkMapper | None:
        """A ``vtkDataSetMapper`` makes the polygon mapper it draws with at its first
        render: make it now, so that the first frame culls as later ones do and draws the
        same pixels.

        A stand-in actor with the reflector's mapper, property and texture (the buffers
        it uploads are the ones the reflector's draws then use) but VTK's own program
        without the property's textures (the reflector's program may be one the frame
        never draws, whose compile would cost a cold start), drawn into a 1x1 target;
        the reflector's shader property is then touched, so that its next draw builds
        its own program again."""
        mapper = self.actor.GetMapper()
        if mapper is None or not mapper.IsA("vtkDataSetMapper"):
            return None
        window = self.renderer.GetRenderWindow()
        stand_in = vtk.vtkActor()
        stand_in.SetMapper(mapper)
        stand_in.SetProperty(self.actor.GetProperty())
        stand_in.SetTexture(self.actor.GetTexture())
        stand_in.SetUserMatrix(self.actor.GetMatrix())
        # VTK's program samples the property's textures (the reflection's maps among
        # them) at texture coordinates a mirror need not have: none are sampled here
        stand_in.GetShaderProperty().AddFragmentShaderReplacement(
            "//VTK::TCoord::Impl", True, "", False
        )
        primer = vtk.vtkRenderer()
        primer.SetRenderWindow(window)
        primer.AutomaticLightCreationOff()
        primer.SetErase(False)
        primer.GetActiveCamera().DeepCopy(self.renderer.GetActiveCamera())
        primer.AddViewProp(stand_in)
        target = RenderTarget(window)
        target.ensure_size(1, 1)
        try:
            with saved_framebuffers(window):
                target.bind_for_drawing()
                primer.Render()
        finally:
            detach_props(primer)
            target.release()
            self.actor.GetShaderProperty().Modified()
            self.renderer.GetActiveCamera().Modified()  # VTK re-sends the main camera
        return drawing_mapper(self.actor)

    def disarm(self) -> None:
        """Draw every face again (the renderer's render has ended)."""
        self.face = None

    def release(self) -> None:
        """Stop watching the mapper and the renderer."""
        self.disarm()
        self._watch(None)
        if self._end_tag:
            self.renderer.RemoveObserver(self._end_tag)
            self._end_tag = 0

    # -- the decision ----------------------------------------------------------------
    def _decision_key(self, checks: SceneChecks) -> tuple:
        actor, mapper = self.actor, self.actor.GetMapper()
        data = mapper.GetInputDataObject(0, 0) if mapper is not None else None
        texture = actor.GetTexture()
        return (
            actor.GetMTime(),  # placement, forced translucency
            actor.GetProperty().GetMTime(),  # opacity, representation, edges, culling
            texture.GetMTime() if texture is not None else None,
            mapper.GetMTime() if mapper is not None else None,  # clipping planes, colours
            None if data is None else (data.__this__, data.GetMTime()),
            self.renderer.GetActiveCamera().GetMTime(),  # eye, near plane, transforms
            None if self.renderer.GetPass() is None else self.renderer.GetPass().__this__,
            id(checks.winding),  # a shape check since
        )

    def _face_to_cull(self, checks: SceneChecks) -> int | None:
        actor, prop = self.actor, self.actor.GetProperty()
        if checks.winding is None:
            return None  # open, or its faces wound both ways
        if (
            prop.GetRepresentation() != vtk.VTK_SURFACE
            or prop.GetEdgeVisibility()
            or prop.GetBackfaceCulling()
            or prop.GetFrontfaceCulling()
            or actor.GetForceTranslucent()
            or actor.HasTranslucentPolygonalGeometry()
        ):
            return None  # the user's own culling stands; a translucent one shows its back
        if self.renderer.GetPass() is not None:
            return None  # a pass may draw it from a light (shadow maps)
        planes = actor.GetMapper().GetClippingPlanes()
        if planes is not None and planes.GetNumberOfItems():
            return None  # a clipped surface is open
        data = mapper_input(actor)
        if data is None or not data.IsA("vtkPolyData") or not checks.shape_current(data):
            return None
        bounds = np.asarray(actor.GetBounds(), float)
        if not np.all(np.isfinite(bounds)) or not self._camera_outside(bounds):
            return None
        if data.GetNumberOfStrips() or data.GetPoints() is None:
            return None  # a strip's triangles alternate their winding
        points = vtk_to_numpy(data.GetPoints().GetData())
        ids = checks.winding.ids
        if len(points) <= int(ids.max(initial=-1)):
            return None
        matrix = matrix_to_numpy(actor.GetMatrix())
        corners = points[ids].astype(float) @ matrix[:3, :3].T + matrix[:3, 3]
        sign = checks.winding.outward(corners, 0.5 * (bounds[0::2] + bounds[1::2]))
        if sign == 0:
            return None
        if self._camera_mirrored():
            sign = -sign  # a mirroring camera transform turns the winding on screen
        return GL_BACK if sign > 0 else GL_FRONT

    def _camera_outside(self, bounds: np.ndarray) -> bool:
        """Whether all of the box ``bounds`` lies beyond the camera's near plane (then the
        camera is outside it, and the near plane opens nothing of it)."""
        camera = self.renderer.GetActiveCamera()
        eye = np.asarray(camera.GetPosition(), float)
        direction = np.asarray(camera.GetDirectionOfProjection(), float)
        corners = np.stack(np.meshgrid(*bounds.reshape(3, 2), indexing="ij"), -1).reshape(-1, 3)
        depth = (corners - eye) @ direction
        near = camera.GetClippingRange()[0]
        return bool(np.min(depth) > near + 1e-6 * max(float(np.ptp(depth)), near))

    def _camera_mirrored(self) -> bool:
        # A plain camera's world-to-clip matrix has a negative determinant (VTK's
        # projection turns the right-handed eye frame into left-handed clip space).
        return bool(np.linalg.det(matrix_to_numpy(composite_matrix(self.renderer))) > 0)

    # -- the GL state around the mapper's draw -----------------------------------------
    def _watch(self, mapper) -> None:
        if self._mapper is not None:
            for tag in self._tags:
                self._mapper.RemoveObserver(tag)
        self._mapper, self._tags = mapper, (0, 0)
        if mapper is None:
            return
        me = weakref.ref(self)
        self._tags = (
            mapper.AddObserver("UpdateShaderEvent", functools.partial(_forward, me, "_draws")),
            mapper.AddObserver("ProgressEvent", functools.partial(_forward, me, "_drawn")),
        )

    def _draws(self) -> None:
        if self.face is not None:
            self._state.vtkglCullFace(self.face)
            self._state.vtkglEnable(GL_CULL_FACE)
            if not self._enabled:
                self.culled_draws += 1
            self._enabled = True

    def _drawn(self) -> None:
        if self._enabled:
            self._state.vtkglDisable(GL_CULL_FACE)
            self._enabled = False


def _forward(ref: weakref.ref, method: str, *_event) -> None:
    """A VTK observer's call passed on to ``method`` of what ``ref`` still holds."""
    target = ref()
    if target is not None:
        getattr(target, method)()

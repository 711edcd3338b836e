"""Where one reflector's reflections come from, per window pixel, which the main view reads.

A distance-corrected lookup (``method="localized"``) searches along each ray, and on a
software rasterizer that search is most of a frame's cost.  :class:`ScreenCache` holds an
RG32F texture of each pixel's hit over the reflector's rectangle on screen: which layer of
the map the search's colour is fetched from and where
(:data:`~pvenvmap.methods.localized_glsl.HIT_GLSL`; 0 where the reflector covers no pixel
centre), filled by the search once per pixel (:mod:`pvenvmap.methods.localized_deferred`)
whenever the camera, the reflector or the map's geometry changed; the main view draws the
reflector with a program that reads its own pixel's hit back (:data:`READ_GLSL`) and
fetches its colour from the map, which costs about what a plain surface costs: frames where
nothing changed search nothing, and nor do frames where only the map's colours did.

The reflector is drawn alone into the cache's renderer with the main camera, its projection
narrowed to the rectangle (:func:`~pvenvmap.geometry.camera_rays.rect_projection`), so that
a texel is the pixel ``gl_FragCoord`` names in the main pass less the rectangle's corner
(:data:`RECT_UNIFORM`), and the fragments of both passes interpolate the same values at the
same pixel centres: where the cache holds a hit its colour is the colour the search would
give there.  A silhouette pixel the main view's multisampling covers but whose centre the
cache missed takes a covered neighbour's hit.  Sized to what the reflector covers, not to
the window, the textures cost what it shows: sixteen mirrors' first frame allocated 16
window-sized caches at 640x480 in 22.5 ms, their rectangles in 2 ms.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..geometry.camera_rays import rect_projection
from ..geometry.sizing import storage_size
from . import vtk_classes as vtk
from .actor_data import change_key, composite_matrix, matrix_to_numpy, numpy_to_matrix
from .cube_capture import detach_props
from .framebuffers import RenderTarget, clear_bound, saved_framebuffers

if TYPE_CHECKING:
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer, vtkRenderWindow

TEXTURE_NAME = "pvenvmapScreen"

RECT_UNIFORM = "pvenvmapScreenRect"
"""The reflector's ``vec4`` uniform: which window pixels (``x0, y0, width, height``) the
cache's texels hold, from its texel (0, 0) on (:attr:`ScreenCache.rect`)."""

READ_GLSL = """
const ivec2 pvenvmapAround[8] = ivec2[8](ivec2(-1, 0), ivec2(1, 0), ivec2(0, -1), ivec2(0, 1),
                                         ivec2(-1, -1), ivec2(1, -1), ivec2(-1, 1), ivec2(1, 1));
vec2 pvenvmapCached(sampler2D screen)
{
  // this pixel's hit from the cache; a silhouette pixel whose centre the cache's
  // single sample missed takes a covered neighbour's
  ivec2 size = ivec2(pvenvmapScreenRect.zw);
  ivec2 p = clamp(ivec2(gl_FragCoord.xy) - ivec2(pvenvmapScreenRect.xy), ivec2(0), size - 1);
  vec2 c = texelFetch(screen, p, 0).rg;
  for (int k = 0; k < 8 && c.x < 0.25; ++k)
  {
    c = texelFetch(screen, clamp(p + pvenvmapAround[k], ivec2(0), size - 1), 0).rg;
  }
  return c;
}
"""
"""GLSL: ``pvenvmapCached(sampler2D)``, the cached hit of this fragment's pixel (x under
0.25: none), read through :data:`RECT_UNIFORM`.  The sampler is a parameter: VTK declares
the property's textures after the ``//VTK::Light::Dec`` tag this is placed at."""


def view_key(renderer: vtkRenderer, actor: vtkActor) -> tuple:
    """What the cached colours depend on besides the map: the window's and the renderer's
    pixels, the camera (view, projection, clipping) and the reflector's placement, data and
    shading (not its shader program, which the cache itself swaps, nor its colours, which
    the main view mixes in live)."""
    window = renderer.GetRenderWindow()
    return (
        tuple(window.GetActualSize()),
        tuple(renderer.GetViewport()),
        tuple(window.GetTileViewport()),
        tuple(window.GetTileScale()),
        tuple(composite_matrix(renderer).GetData()),
        bool(renderer.GetActiveCamera().GetParallelProjection()),
        change_key(actor),
        actor.GetProperty().GetInterpolation(),
        actor.GetProperty().GetRepresentation(),
    )


def can_cache(actor: vtkActor) -> bool:
    """Whether one colour per pixel holds what the main view draws of ``actor``.

    Not for a translucent reflector (the main view blends its hidden layers, which the
    cache does not hold), a flat-shaded one or one with its edges shown (its pixels on a
    facet's edge are the multisampled blend of two facets' colours, the cache's one
    facet's), or wires and points.
    """
    prop = actor.GetProperty()
    return (
        prop.GetOpacity() >= 1.0
        and not actor.GetForceTranslucent()
        and prop.GetInterpolation() != vtk.VTK_FLAT
        and not prop.GetEdgeVisibility()
        and prop.GetRepresentation() == vtk.VTK_SURFACE
    )


class ScreenCache:
    """A texture of where one reflector's reflections come from, as large as its rectangle
    on screen.

    Parameters
    ----------
    render_window : vtkOpenGLRenderWindow
    """

    def __init__(self, render_window: vtkRenderWindow) -> None:
        self._window = render_window
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetRenderWindow(render_window)
        self.renderer.SetBackground(0.0, 0.0, 0.0)
        self.renderer.SetBackgroundAlpha(0.0)  # alpha 0: no reflector at this pixel
        self.renderer.AutomaticLightCreationOff()
        self.renderer.SetUseDepthPeeling(False)
        # written by the search's quad, which tests no depth
        self.target = RenderTarget(render_window, depth=False, floats=True, pairs=True)
        self.key = None  # what the hits it holds were searched for (the caller's key)
        self.rect = (0, 0, 1, 1)  # the window pixels its texels from (0, 0) on hold
        self.draws = 0

    @property
    def texture(self):
        """The ``vtkTexture`` the main pass reads (:data:`TEXTURE_NAME`)."""
        return self.target.texture

    def prepare(self) -> None:
        """Storage before any program samples it."""
        if self.target.size == (0, 0):
            self.target.ensure_size(1, 1)
            self.target.clear((0.0, 0.0, 0.0))

    def draw(
        self,
        actor: vtkActor,
        renderer: vtkRenderer,
        target: RenderTarget,
        *,
        rect: tuple[int, int, int, int],
    ) -> tuple[int, int, int, int]:
        """Draw ``actor`` alone as ``renderer``'s camera sees ``rect`` of the window into
        ``target`` (with a depth buffer), which is sized to hold it as the cache is.

        The actor's program must write what the target holds while this runs (the
        caller sets it to: the rays the search then fills the cache from).  ``rect``
        (``(x0, y0, width, height)`` window pixels) must hold all the actor covers: only
        it is drawn, into texels ``(0, 0)`` to ``(width, height)`` of the targets, with
        the camera's projection narrowed to it
        (:func:`~pvenvmap.geometry.camera_rays.rect_projection`), so that texel ``(i, j)``
        is window pixel ``(x0 + i, y0 + j)`` (:attr:`rect`).  In a tiled render (a
        screenshot's ``scale``) or a stereo one, whose projections VTK makes per tile or
        eye, the targets are the window's size and ``rect`` is drawn where it lies.

        Returns
        -------
        tuple of int
            The rectangle of the targets drawn: what the search reads and writes (no
            pixel where ``rect`` has none: nothing is drawn).
        """
        window = self._window
        if rect[2] <= 0 or rect[3] <= 0:
            self.rect = tuple(int(v) for v in rect)  # out of view: no pixel to hold
            return (0, 0, 0, 0)
        ren = self.renderer
        props = ren.GetViewProps()
        if props.GetNumberOfItems() != 1 or props.GetItemAsObject(0) is not actor:
            detach_props(ren)
            ren.AddViewProp(actor)
        camera = ren.GetActiveCamera()
        camera.DeepCopy(renderer.GetActiveCamera())
        x0, y0, width, height = (int(v) for v in rect)
        size = tuple(int(v) for v in window.GetActualSize())
        if tuple(window.GetTileScale()) != (1, 1) or window.GetStereoRender():
            needed, drawn, self.rect = size, (x0, y0, width, height), (0, 0, *size)
            ren.SetViewport(renderer.GetViewport())
        else:
            needed, drawn, self.rect = (width, height), (0, 0, width, height), rect
            viewport = (*renderer.GetOrigin(), *renderer.GetSize())
            projection = matrix_to_numpy(
                camera.GetProjectionTransformMatrix(viewport[2] / max(viewport[3], 1), -1, 1)
            )
            narrowed = rect_projection(rect, viewport) @ projection
            camera.SetExplicitProjectionTransformMatrix(numpy_to_matrix(narrowed))
            camera.UseExplicitProjectionTransformMatrixOn()
            ren.SetViewport(0.0, 0.0, width / max(size[0], 1), height / max(size[1], 1))
        self.target.ensure_size(*storage_size(needed, self.target.size))
        # shared by the window's reflectors, largest first: grown, never shrunk
        target.ensure_size(*storage_size(needed, target.size, shrink=False))
        # Without this a reflector moved under a still camera drew nothing here: VTK
        # kept the matrices it had sent with the camera copied last
        camera.Modified()
        with saved_framebuffers(window):
            target.bind_for_drawing()
            # sized to what the actor can cover, the targets are cleared whole
            ren.SetErase(False)
            clear_bound(window)
            ren.Render()
        self.draws += 1
        return drawn

    def release(self) -> None:
        """Drop the actor (without releasing its GPU data) and free the texture."""
        detach_props(self.renderer)
        self.target.release()
        self.key = None

"""``localized``'s search run once per pixel: a G-buffer of rays, searched in a quad pass.

Drawn as a surface, the search runs once per *fragment*, and a software rasterizer shades
fragments in blocks of pixels with the lanes a triangle misses masked off but computed:
a mesh whose triangles are a pixel or smaller (a million-triangle sphere, a fine
isosurface) runs the search many times per pixel it shows.  Here the reflector is drawn
alone with a program that only writes each pixel's ray (its start, lifted off the
surface, and its reflected direction, in the map's frame, :data:`GBUFFER_IMPL`) into two
float textures; one quad then searches each covered pixel once
(:class:`DeferredSearch`), into the screen cache that the main view reads its
reflections from (:mod:`pvenvmap.render.screen_cache`).  What the quad writes is where
each ray's colour is fetched (the layer and the point in it), not the colour: the main
view fetches it, so a map recaptured for its colours alone (lights or colours changed, no
geometry) shows its new colours without a search.

The quad runs the same GLSL (:data:`~pvenvmap.methods.localized_glsl.SEARCH_GLSL`) on
the same 32-bit inputs the fragment would have computed, so a pixel's colour is the
one the search in the surface's own program gives there.
"""

from __future__ import annotations

import weakref
from typing import TYPE_CHECKING, ClassVar

from ..render.depth_maps import DEPTH_GLSL
from ..render.framebuffers import QuadPass, RenderTarget
from .cubemap import cube_lookup_glsl
from .localized_glsl import BOX_SLOTS, SEARCH_GLSL

if TYPE_CHECKING:
    from vtkmodules.vtkRenderingCore import vtkRenderWindow

GBUFFER_IMPL = """
  gl_FragData[0] = vec4(pvenvmapOrigin, 1.0);
  gl_FragData[1] = vec4(pvenvmapR, 1.0);
"""
"""GLSL after ``LOCALIZED_IMPL``: the ray this fragment would search (alpha 1: covered)."""

SAMPLERS = (
    "pvenvmapTexture",
    "pvenvmapDistance",
    "pvenvmapSelfTexture",
    "pvenvmapSelfDistance",
    "pvenvmapBackTexture",
    "pvenvmapBackDistance",
    "pvenvmapShellDistance",
)
"""The search's textures, in :func:`pvenvmapLocalized`'s order of parameters."""

FLOATS = (
    "pvenvmapScale",
    "pvenvmapFar",
    "pvenvmapSearch",
    "pvenvmapBias",
    "pvenvmapSelfFar",
    "pvenvmapBackFar",
    "pvenvmapShellFar",
    "pvenvmapNear",
    "pvenvmapSelfNear",
    "pvenvmapBackNear",
    "pvenvmapShellNear",
)
"""The search's float uniforms (the surface's program has them as custom uniforms)."""

BOXES = "pvenvmapBoxes"
"""The search's one float-array uniform: ``float[6 * BOX_SLOTS]``, the bounds
``(xmin, xmax, ...)`` of the boxes that hold everything the captures drew, about the capture
point in the map's frame (:data:`~pvenvmap.methods.localized_glsl.BOX_SLOTS`)."""


def search_fragment_shader(*, self_layer: bool, back_layer: int) -> str:
    """The quad's fragment program: each covered pixel's ray searched once, and where it
    met what it shows recorded (:data:`~pvenvmap.methods.localized_glsl.HIT_GLSL`)."""
    declarations = "".join(f"uniform sampler2D {name};\n" for name in SAMPLERS)
    declarations += "".join(f"uniform float {name};\n" for name in FLOATS)
    declarations += f"uniform float {BOXES}[{6 * BOX_SLOTS}];\n"
    arguments = ", ".join(SAMPLERS)
    return f"""//VTK::System::Dec
//VTK::Output::Dec
in vec2 sourceCoord;
uniform float pvenvmapRectX, pvenvmapRectY, pvenvmapRectWidth, pvenvmapRectHeight;
uniform sampler2D pvenvmapRayOrigins;
uniform sampler2D pvenvmapRayDirections;
{declarations}
#define PVENVMAP_SELF_LAYER {int(self_layer)}
#define PVENVMAP_BACK_LAYER {int(back_layer)}
#define PVENVMAP_RECORD_HITS 1
{cube_lookup_glsl()}
{DEPTH_GLSL}
{SEARCH_GLSL}
void main()
{{
  // sourceCoord runs over the rectangle drawn: this pixel's centre
  ivec2 pixel = ivec2(vec2(pvenvmapRectX, pvenvmapRectY)
                      + sourceCoord * vec2(pvenvmapRectWidth, pvenvmapRectHeight));
  vec4 origin = texelFetch(pvenvmapRayOrigins, pixel, 0);
  // Discarded, not written (the pass clears the rectangle first): llvmpipe skips the
  // rest of the program for a block of pixels that all discard, but runs all of it,
  // masked, for a block whose pixels return (docs/performance.md, "Measured choices").
  if (origin.a < 0.5) discard;  // no reflector here
  vec3 r = texelFetch(pvenvmapRayDirections, pixel, 0).xyz;
  pvenvmapLocalized({arguments}, origin.xyz, r);
  gl_FragData[0] = vec4(pvenvmapHitRecord, 0.0, 1.0);
}}
"""


def _forget(window_key: str, user: int) -> None:
    rays, users = DeferredSearch._shared.get(window_key, (None, set()))
    users.discard(user)
    if rays is not None and not users:
        del DeferredSearch._shared[window_key]


class DeferredSearch:
    """The rays of one reflector's pixels, and the pass that searches them.

    Parameters
    ----------
    render_window : vtkOpenGLRenderWindow
    """

    # One pair of float textures per window, whatever its reflectors, as large as the
    # largest one's rectangle on screen (ScreenCache.draw): each draws its rays and searches
    # them before the next does.  Window address -> (target, its users).
    _shared: ClassVar[dict[str, tuple[RenderTarget, set[int]]]] = {}

    def __init__(self, render_window: vtkRenderWindow) -> None:
        self._window = render_window
        self._window_key = render_window.__this__
        rays, users = self._shared.get(self._window_key, (None, set()))
        if rays is None:
            # colour 0: ray start (xyz, alpha 1 where covered); colour 1: direction
            rays = RenderTarget(render_window, colours=2, floats=True)
            self._shared[self._window_key] = (rays, users)
        users.add(id(self))
        # A search dropped without release() (its plotter never closed) must not keep the
        # window's rays, and the window with them, for the session.
        weakref.finalize(self, _forget, self._window_key, id(self))
        self.rays = rays
        self._passes: dict[tuple[bool, bool], QuadPass] = {}
        self.searches = 0

    def search(
        self,
        destination: RenderTarget,
        textures: dict,
        floats: dict[str, float],
        *,
        boxes: tuple[float, ...],
        rect: tuple[int, int, int, int],
        self_layer: bool,
        back_layer: int,
    ) -> None:
        """Search the pixels of ``rect`` (``(x0, y0, width, height)``) that :attr:`rays`
        holds into ``destination`` (an RG32F target of the same size): each one's hit
        (:data:`~pvenvmap.methods.localized_glsl.HIT_GLSL`), 0 where no ray is: the
        destination is cleared whole first (it holds one reflector's rectangle).

        ``textures`` maps each of :data:`SAMPLERS` to a ``vtkTextureObject``, ``floats``
        each of :data:`FLOATS` to its value; ``boxes`` is :data:`BOXES`' values.
        On a software rasterizer a block of pixels without a ray is skipped, but one
        beside a covered pixel costs what that one does, so ``rect`` should be no larger
        than what the reflector covers
        (:func:`pvenvmap.geometry.camera_rays.screen_rect`).
        """
        if rect[2] <= 0 or rect[3] <= 0:
            return
        layers = (bool(self_layer), int(back_layer))
        quad = self._passes.get(layers)
        if quad is None:
            quad = QuadPass(
                self._window,
                search_fragment_shader(self_layer=layers[0], back_layer=layers[1]),
            )
            self._passes[layers] = quad
        x0, y0, width, height = (float(v) for v in rect)
        quad.draw(
            destination,
            tuple(int(v) for v in rect),
            self.rays.texture_object(0),
            "pvenvmapRayOrigins",
            clear=True,
            textures={"pvenvmapRayDirections": self.rays.texture_object(1), **textures},
            arrays={BOXES: list(boxes)},
            pvenvmapRectX=x0,
            pvenvmapRectY=y0,
            pvenvmapRectWidth=width,
            pvenvmapRectHeight=height,
            **{name: floats[name] for name in FLOATS},
        )
        self.searches += 1

    def release(self) -> None:
        """Free the passes' vertex arrays, and the rays once no reflector of the window
        uses them."""
        for quad in self._passes.values():
            quad.release()
        self._passes = {}
        rays, users = self._shared.get(self._window_key, (None, set()))
        if rays is not None and users <= {id(self)}:
            rays.release()  # the last user, while its context is there
        _forget(self._window_key, id(self))

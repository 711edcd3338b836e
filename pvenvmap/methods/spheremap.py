"""The seed's method: six faces remapped through the disc mesh into a sphere map.

Stage 1 captures the faces oriented to the view (the front face looks back
at the viewer), stage 2 renders the disc mesh into a sphere map, stage 3
looks the map up per fragment with GL_SPHERE_MAP coordinates of the
eye-space reflection.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ..geometry import sizing
from ..render import surface_shader
from ..render.disc_remap import DiscRemap
from .base import CaptureJob
from .cube_faces import CubeFacesMethod
from .registry import register
from .shaded import ShadedMethod

if TYPE_CHECKING:
    from collections.abc import Sequence

    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer, vtkTexture

    from ..options import ReflectionOptions
    from ..render.surface_shader import ShaderVariant


SPHEREMAP_LOOKUP = """
vec2 pvenvmapSphereMap(vec3 r)
{
  // GL_SPHERE_MAP: m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2)
  float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
  return r.xy / max(m, 1e-12) + 0.5;
}
"""


@register
class SphereMapMethod(ShadedMethod, CubeFacesMethod):
    """``method="spheremap"``: the seed's three stages, looked up per fragment."""

    name: ClassVar[str] = "spheremap"
    view_dependent: ClassVar[bool] = True

    def __init__(self, renderer: vtkRenderer, actor: vtkActor, options: ReflectionOptions) -> None:
        super().__init__(renderer, actor, options)
        self.remap = DiscRemap(self.window, self.capture.atlas)

    @classmethod
    def lookup(cls, variant: ShaderVariant):
        shade = surface_shader.shade(
            "texture(pvenvmapTexture, pvenvmapSphereMap(pvenvmapR)).rgb", variant
        )
        # A PBR material's irradiance is an atlas of the faces.  Imported here: importing
        # the cube map's module first would register it first (methods.names()'s order).
        from .cubemap import cube_lookup_glsl

        cube = cube_lookup_glsl() if variant.pbr else ""
        return [
            ("fragment", "//VTK::Light::Dec", "//VTK::Light::Dec\n" + SPHEREMAP_LOOKUP + cube),
            (
                "fragment",
                "//VTK::Light::Impl",
                surface_shader.lighting(variant) + surface_shader.VIEW_AND_REFLECT + shade,
            ),
        ]

    def map_texture(self) -> vtkTexture:
        return self.remap.target.texture

    @property
    def lookup_scale(self) -> float:
        return self.capture.scale

    def prepare(self, background: Sequence[float]) -> None:
        super().prepare(background)
        target = self.remap.target
        if target.size == (0, 0):
            target.ensure_size(1, 1)
            target.clear(background)

    def finish(self, job: CaptureJob) -> None:
        size = sizing.map_size(job.face_size, screen_diameter=job.screen_diameter)
        subdivisions = sizing.disc_subdivisions(self.options.subdivisions, job.face_size, size)
        self.remap.set_mesh(subdivisions, self.capture.scale)
        self.remap.set_source(self.shown_atlas(self.capture.atlas, self.capture.scale))
        self.remap.render(size, job.background)

    def images(self) -> dict[str, np.ndarray]:
        out = super().images()
        if self.remap.target.size != (0, 0):
            out["sphere_map"] = self.remap.target.read_rgb()
        return out

    def release(self) -> None:
        super().release()
        self.remap.release()

"""The seed's per-vertex texgen: sphere-map coordinates made per vertex and interpolated."""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

from ..render import surface_shader
from .registry import register
from .spheremap import SPHEREMAP_LOOKUP, SphereMapMethod

if TYPE_CHECKING:
    from ..render.surface_shader import ShaderVariant


_VERTEX_COORDINATES = """//VTK::Light::Impl
  {
    vec3 pvenvmapView = pvenvmapParallel == 1 ? vec3(0.0, 0.0, -1.0)
                                              : normalize(vertexVCVSOutput.xyz);
    vec3 pvenvmapN = normalize(normalVCVSOutput);
    pvenvmapSTVSOutput =
        pvenvmapSphereMap(pvenvmapEyeToMap * reflect(pvenvmapView, pvenvmapN));
  }
"""


@register
class SphereMapVertexMethod(SphereMapMethod):
    """``method="spheremap_vertex"``: the seed's map, coordinates per vertex as GL_SPHERE_MAP
    texgen makes them.  Needs point normals (smooth shading)."""

    name: ClassVar[str] = "spheremap_vertex"
    # The seed's per-vertex texgen: no PBR shading, but a rough material still blurs the
    # atlas the sphere map is remapped from.
    shades_material: ClassVar[bool] = False

    @classmethod
    def lookup(cls, variant: ShaderVariant):
        if not variant.point_normals:
            raise ValueError(
                "method 'spheremap_vertex' computes its coordinates per vertex and needs "
                "point normals: use smooth shading (smooth_shading=True) or a per-fragment method"
            )
        shade = surface_shader.shade("texture(pvenvmapTexture, pvenvmapSTVSOutput).rgb", variant)
        return [
            (
                "vertex",
                "//VTK::Light::Dec",
                "//VTK::Light::Dec\nout vec2 pvenvmapSTVSOutput;\n" + SPHEREMAP_LOOKUP,
            ),
            ("vertex", "//VTK::Light::Impl", _VERTEX_COORDINATES),
            # Edges are drawn through a geometry shader, which must pass the
            # coordinates on (VTK renames the fragment shader's VSOutput
            # inputs to GSOutput when there is one).
            (
                "geometry",
                "//VTK::Light::Dec",
                "//VTK::Light::Dec\nin vec2 pvenvmapSTVSOutput[];\nout vec2 pvenvmapSTGSOutput;\n",
            ),
            (
                "geometry",
                "//VTK::Light::Impl",
                "//VTK::Light::Impl\n    pvenvmapSTGSOutput = pvenvmapSTVSOutput[i];\n",
            ),
            ("fragment", "//VTK::Light::Dec", "//VTK::Light::Dec\nin vec2 pvenvmapSTVSOutput;\n"),
            ("fragment", "//VTK::Light::Impl", surface_shader.lighting(variant) + shade),
        ]

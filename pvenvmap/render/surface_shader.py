"""Stage 3's shared part: the GLSL every shaded method builds on.

A method textures its reflector through shader replacements on the actor's
``vtkOpenGLShaderProperty``.  This module gives each one the eye-space
position and normal whatever VTK's lighting does (:func:`surface_replacements`),
the reflection ``r = reflect(view, normal)`` rotated with ``pvenvmapEyeToMap``
into the frame its map was captured in (:data:`VIEW_AND_REFLECT`; that
rotation is what lets a map that is not recaptured every frame still face the
right way), and the final colour with lighting and edges mixed back in
(:func:`shade`).  The map lookups themselves belong to the methods
(:mod:`pvenvmap.methods`).
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import numpy as np

from . import material
from .vtk_classes import VTK_FLAT, VTK_SURFACE

if TYPE_CHECKING:
    from collections.abc import Sequence

    from vtkmodules.vtkCommonDataModel import vtkDataSet
    from vtkmodules.vtkRenderingCore import vtkActor


TEXTURE_NAME = "pvenvmapTexture"

# VTK declares ``uniform sampler2D pvenvmapTexture`` itself, because the
# texture is set on the property under that name.
#
# Custom uniforms (declared by VTK from the shader property):
#   pvenvmapEyeToMap (mat3), pvenvmapParallel (int),
#   pvenvmapReflectivity (float), pvenvmapScale (float)

VIEW_AND_REFLECT = """
  vec3 pvenvmapView = pvenvmapParallel == 1 ? vec3(0.0, 0.0, -1.0) : normalize(vertexVC.xyz);
  vec3 pvenvmapR = pvenvmapEyeToMap * reflect(pvenvmapView, normalize(normalVCVSOutput));
"""

# VTK writes the eye-space position and normal into its shaders only where it
# lights a primitive: not when the renderer has no lights, not for lines or
# for edges drawn without normals.  A mirror needs both whatever the lights,
# so these replacements take the tags over (before VTK's own code runs) and
# always emit what VTK emits for a lit surface; VTK's lighting, where it runs,
# finds the same names.  Which normal code is right depends on the data: VTK
# uploads point normals only for a smooth-shaded actor that has them.
_SURFACE_VERTEX = [
    ("//VTK::PositionVC::Dec", "out vec4 vertexVCVSOutput;"),
    ("//VTK::Camera::Dec", "uniform mat4 MCDCMatrix;\nuniform mat4 MCVCMatrix;"),
    (
        "//VTK::PositionVC::Impl",
        "vertexVCVSOutput = MCVCMatrix * vertexMC;\n  gl_Position = MCDCMatrix * vertexMC;",
    ),
]
_POINT_NORMAL_VERTEX = [
    (
        "//VTK::Normal::Dec",
        "in vec3 normalMC;\nuniform mat3 normalMatrix;\nout vec3 normalVCVSOutput;",
    ),
    ("//VTK::Normal::Impl", "normalVCVSOutput = normalMatrix * normalMC;"),
]
_SURFACE_FRAGMENT = [
    ("//VTK::PositionVC::Dec", "in vec4 vertexVCVSOutput;"),
    ("//VTK::PositionVC::Impl", "vec4 vertexVC = vertexVCVSOutput;"),
]
_POINT_NORMAL_FRAGMENT = [
    ("//VTK::Normal::Dec", "in vec3 normalVCVSOutput;"),
    (
        "//VTK::Normal::Impl",
        "vec3 normalVCVSOutput = normalize(normalVCVSOutput);\n"
        "  if (gl_FrontFacing == false) { normalVCVSOutput = -normalVCVSOutput; }",
    ),
]
# Flat shading: the facet's normal from the screen-space derivatives of the
# eye-space position, turned towards the viewer, as VTK does.
_FACET_NORMAL_FRAGMENT = [
    ("//VTK::Normal::Dec", ""),
    (
        "//VTK::Normal::Impl",
        """vec3 normalVCVSOutput = normalize(cross(dFdx(vertexVC.xyz), dFdy(vertexVC.xyz)));
  if (pvenvmapParallel == 1 ? normalVCVSOutput.z < 0.0
                            : dot(normalVCVSOutput, vertexVC.xyz) > 0.0)
  { normalVCVSOutput = -normalVCVSOutput; }""",
    ),
]


def surface_replacements(*, point_normals: bool, pbr: bool = False) -> list[tuple[str, str, str]]:
    """Replacements that give every primitive an eye-space position and normal.

    Parameters
    ----------
    point_normals : bool
        Whether VTK uploads point normals for the actor (smooth shading and
        a ``Normals`` array); otherwise each facet's own normal is used.
    pbr : bool, default: False
        Also declare the PBR material's uniforms and functions (:mod:`material`).

    Returns
    -------
    list of tuple of str
        ``(stage, tag, code)``; ``code`` replaces the tag and does not keep it,
        so that VTK adds nothing of its own there.
    """
    vertex = _SURFACE_VERTEX + (_POINT_NORMAL_VERTEX if point_normals else [])
    surface = _SURFACE_FRAGMENT
    if pbr:
        tag, code = surface[0]
        surface = [(tag, code + material.PBR_DECLARATIONS), *surface[1:]]
    fragment = surface + (_POINT_NORMAL_FRAGMENT if point_normals else _FACET_NORMAL_FRAGMENT)
    return [("vertex", tag, code) for tag, code in vertex] + [
        ("fragment", tag, code) for tag, code in fragment
    ]


# VTK mixes a surface's edges into its colours before lighting (``emix`` is
# how much of this fragment is edge); a mirror replaces those colours, so the
# edges are mixed in again on top of the reflection.
_EDGES = "\n  gl_FragData[0].rgb = mix(gl_FragData[0].rgb, edgeColor, emix * edgeOpacity);\n"


def shade(env_expression: str, variant: ShaderVariant) -> str:
    """GLSL that writes the fragment's colour from the environment colour expression."""
    lit, edges = variant.lit, variant.edges
    tail = (_EDGES if edges else "") + SHADOW_BAKE_TAIL
    if variant.pbr:
        return material.pbr_shade(env_expression, material.IRRADIANCE_LOOKUP) + tail
    if not lit:
        return (
            f"""
  gl_FragData[0] = vec4({env_expression}, opacity);
"""
            + tail
        )
    return (
        f"""
  vec3 pvenvmapEnv = {env_expression};
  gl_FragData[0].rgb = mix(gl_FragData[0].rgb, pvenvmapEnv, pvenvmapReflectivity);
"""
        + tail
    )


WIRE_REFLECTIVITY = 0.5
"""The most of a wire or point mirror's colour that is reflection.

A mirror drawn as wires (``style="wireframe"``) or points reflects in every
wire; at full reflectivity a wire reflecting the background is the background's
colour and the wires vanish.  Half their own lit colour keeps them visible.
"""


def mirror_reflectivity(actor: vtkActor, requested: float) -> float:
    """How much of the reflector's colour is its reflection: ``requested``
    (the ``reflectivity`` option), at most :data:`WIRE_REFLECTIVITY` for wires and points."""
    if actor.GetProperty().GetRepresentation() != VTK_SURFACE:
        return min(float(requested), WIRE_REFLECTIVITY)
    return float(requested)


@dataclasses.dataclass(frozen=True)
class ShaderVariant:
    """What a reflector's shader code depends on besides its method.

    Parameters
    ----------
    lit : bool, default: False
        Whether the surface's own lighting shows through (``reflectivity``
        below 1).  A pure mirror shows only its environment, so VTK's
        lighting code is left out of its fragment shader altogether
        (docs/performance.md, "the unlit mirror").
    point_normals : bool, default: True
        Whether VTK uploads point normals (:func:`surface_replacements`).
    edges : bool, default: False
        Whether the actor shows its edges (``show_edges=True``).
    pbr : bool, default: False
        Whether the reflector is shaded with its PBR material (:mod:`material`):
        Fresnel, irradiance and the lights' highlights, in place of the
        ``reflectivity`` mix (``lit`` is then False).
    render_pass : bool, default: False
        Whether the renderer draws through a render pass (``enable_shadows``,
        ``enable_ssao``, ...): the passes put their own code at VTK's lighting tag (a
        shadow map's depth, SSAO's positions and normals), which then stays in the
        shader of a pure mirror too (:func:`lighting`).
    """

    lit: bool = False
    point_normals: bool = True
    edges: bool = False
    pbr: bool = False
    render_pass: bool = False

    @classmethod
    def of(
        cls,
        actor: vtkActor,
        data: vtkDataSet,
        *,
        lit: bool,
        pbr: bool = False,
        render_pass: bool = False,
    ) -> ShaderVariant:
        """The variant ``actor`` needs for the data set ``data`` it draws now."""
        prop = actor.GetProperty()
        point_normals = (
            prop.GetInterpolation() != VTK_FLAT and data.GetPointData().GetNormals() is not None
        )
        return cls(
            lit=lit and not pbr,
            point_normals=bool(point_normals),
            edges=bool(prop.GetEdgeVisibility()),
            pbr=pbr,
            render_pass=bool(render_pass),
        )


def replacements(
    variant: ShaderVariant, lookup: Sequence[tuple[str, str, str]]
) -> list[tuple[str, str, str]]:
    """A method's full set of shader replacements ``(stage, tag, code)``.

    Parameters
    ----------
    variant : ShaderVariant
    lookup : list of tuple of str
        The method's own replacements: its map lookup, placed at VTK's
        ``//VTK::Light::*`` tags (:func:`shade` writes the colour).

    Returns
    -------
    list of tuple of str
        ``stage`` is ``"vertex"``, ``"geometry"`` or ``"fragment"``; ``code``
        replaces the tag, and begins with the tag wherever VTK's own code for
        it stays.  :func:`surface_replacements` come first.
    """
    out = surface_replacements(point_normals=variant.point_normals, pbr=variant.pbr)
    # VTK multiplies by a texture at //VTK::TCoord::Impl; the reflector's
    # texture is applied here instead, so that step is dropped.
    out.append(("fragment", "//VTK::TCoord::Impl", ""))
    return out + list(lookup)


def lighting(variant: ShaderVariant) -> str:
    """VTK's own lighting code, kept where it is mixed in or a render pass hooks its tag."""
    return "//VTK::Light::Impl\n" if variant.lit or variant.render_pass else ""


# VTK's shadow-map bake (vtkShadowMapBakerPass) writes the light's depth into the colour at
# VTK's lighting tag, which the reflector's own colour, written after it, overwrote: every
# mirror cast a wrong shadow.  The bake's line becomes a macro (a post replacement) and the
# bake is written after the colour (SHADOW_BAKE_TAIL, at the end of shade()).
_SHADOW_BAKE_LINE = "gl_FragData[0].r = exp(depthC * ldepth);"
_SHADOW_BAKE_DEFINE = "\n#define PVENVMAP_SHADOW_BAKE exp(depthC * ldepth)\n"
SHADOW_BAKE_TAIL = """
#ifdef PVENVMAP_SHADOW_BAKE
  gl_FragData[0].r = PVENVMAP_SHADOW_BAKE;
#endif
"""
"""GLSL after a reflector's colour: in a shadow map's bake, the depth the bake writes."""
POST_REPLACEMENTS = (("fragment", _SHADOW_BAKE_LINE, _SHADOW_BAKE_DEFINE),)
"""``(stage, text, code)`` replaced after VTK's own replacements and its passes'."""


_UNIFORMS = ("pvenvmapEyeToMap", "pvenvmapParallel", "pvenvmapReflectivity", "pvenvmapScale")


def install(actor: vtkActor, code: Sequence[tuple[str, str, str]]) -> None:
    """Install shader replacements ``(stage, tag, code)`` on ``actor`` (:func:`replacements`)."""
    shader_property = actor.GetShaderProperty()
    add = {
        "vertex": shader_property.AddVertexShaderReplacement,
        "geometry": shader_property.AddGeometryShaderReplacement,
        "fragment": shader_property.AddFragmentShaderReplacement,
    }
    for stage, tag, text in code:
        add[stage](tag, True, text, False)
    for stage, text, replacement in POST_REPLACEMENTS:
        add[stage](text, False, replacement, False)


def uninstall(
    actor: vtkActor, code: Sequence[tuple[str, str, str]], *, uniforms: bool = True
) -> None:
    """Remove what :func:`install` added for ``code``, and the shared uniforms unless
    ``uniforms`` is False (code about to be replaced keeps the values it is drawn with)."""
    shader_property = actor.GetShaderProperty()
    clear = {
        "vertex": shader_property.ClearVertexShaderReplacement,
        "geometry": shader_property.ClearGeometryShaderReplacement,
        "fragment": shader_property.ClearFragmentShaderReplacement,
    }
    for stage, tag, _ in code:
        clear[stage](tag, True)
    for stage, text, _ in POST_REPLACEMENTS:
        clear[stage](text, False)
    if not uniforms:
        return
    for stage_uniforms in (
        shader_property.GetFragmentCustomUniforms(),
        shader_property.GetVertexCustomUniforms(),
    ):
        for name in _UNIFORMS:
            stage_uniforms.RemoveUniform(name)


def set_uniforms(
    actor: vtkActor, *, eye_to_map, parallel: bool, reflectivity: float, scale: float
) -> None:
    """Update the per-frame uniforms on both shader stages."""
    shader_property = actor.GetShaderProperty()
    # VTK passes the nine floats through untransposed and GLSL reads them
    # column by column, so the list is column-major.
    matrix = [float(x) for x in np.asarray(eye_to_map, dtype=float).T.ravel()]
    for uniforms in (
        shader_property.GetFragmentCustomUniforms(),
        shader_property.GetVertexCustomUniforms(),
    ):
        uniforms.SetUniformMatrix3x3("pvenvmapEyeToMap", matrix)
        uniforms.SetUniformi("pvenvmapParallel", int(parallel))
        uniforms.SetUniformf("pvenvmapReflectivity", float(reflectivity))
        uniforms.SetUniformf("pvenvmapScale", float(scale))

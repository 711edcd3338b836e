"""Stage 3: GLSL that textures a reflector with its environment.

Each method is a set of shader replacements on the reflector's
``vtkOpenGLShaderProperty``.  All of them compute the eye-space reflection
``r = reflect(view, normal)`` and rotate it with ``pvenvmapEyeToMap`` into
the frame the map was captured in; that rotation is what lets a map that is
not recaptured every frame (the cube map, or policies other than ``"auto"``)
still face the right way.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from . import cube

TEXTURE_NAME = "pvenvmapTexture"

# VTK declares ``uniform sampler2D pvenvmapTexture`` itself, because the
# texture is set on the property under that name.
#
# Custom uniforms (declared by VTK from the shader property):
#   pvenvmapEyeToMap (mat3), pvenvmapParallel (int),
#   pvenvmapReflectivity (float), pvenvmapScale (float)

_VIEW_AND_REFLECT = """
  vec3 pvenvmapView = pvenvmapParallel == 1 ? vec3(0.0, 0.0, -1.0) : normalize(vertexVC.xyz);
  vec3 pvenvmapR = pvenvmapEyeToMap * reflect(pvenvmapView, normalize(normalVCVSOutput));
"""

_SPHEREMAP_LOOKUP = """
vec2 pvenvmapSphereMap(vec3 r)
{
  // GL_SPHERE_MAP: m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2)
  float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
  return r.xy / max(m, 1e-12) + 0.5;
}
"""


def _vec3_array(name: str, vectors) -> str:
    items = ", ".join("vec3({:.1f}, {:.1f}, {:.1f})".format(*v) for v in vectors)
    return f"const vec3 {name}[6] = vec3[6]({items});"


def cube_lookup_glsl(frames=None) -> str:
    """GLSL function ``pvenvmapCubeMap(vec3 d) -> vec2`` (atlas coordinates).

    Generated from :func:`pvenvmap.cube.face_frames` so that the shader and
    the numpy reference (:func:`pvenvmap.cube.direction_to_atlas`) share one
    definition of the faces.
    """
    frames = cube.face_frames() if frames is None else frames
    forwards = np.array([f.forward for f in frames])
    slot = {}
    for i, f in enumerate(forwards):
        axis = int(np.argmax(np.abs(f)))
        slot[(axis, f[axis] > 0)] = i
    return f"""
{_vec3_array("pvenvmapForward", forwards)}
{_vec3_array("pvenvmapRight", [f.right for f in frames])}
{_vec3_array("pvenvmapUp", [f.up for f in frames])}
vec2 pvenvmapCubeMap(vec3 d)
{{
  vec3 a = abs(d);
  int face;
  if (a.z >= a.x && a.z >= a.y) face = d.z > 0.0 ? {slot[(2, True)]} : {slot[(2, False)]};
  else if (a.x >= a.y) face = d.x > 0.0 ? {slot[(0, True)]} : {slot[(0, False)]};
  else face = d.y > 0.0 ? {slot[(1, True)]} : {slot[(1, False)]};
  float depth = dot(d, pvenvmapForward[face]);
  vec2 ab = vec2(dot(d, pvenvmapRight[face]), dot(d, pvenvmapUp[face])) / depth;
  vec2 local = 0.5 + 0.5 * ab / pvenvmapScale;
  return vec2((float(face % 3) + local.x) / 3.0, (float(face / 3) + local.y) / 2.0);
}}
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


def surface_replacements(*, point_normals: bool) -> list[tuple[str, str, str]]:
    """Replacements that give every primitive an eye-space position and normal.

    Parameters
    ----------
    point_normals : bool
        Whether VTK uploads point normals for the actor (smooth shading and
        a ``Normals`` array); otherwise each facet's own normal is used.

    Returns
    -------
    list of tuple of str
        ``(stage, tag, code)``; ``code`` replaces the tag and does not keep it,
        so that VTK adds nothing of its own there.
    """
    vertex = _SURFACE_VERTEX + (_POINT_NORMAL_VERTEX if point_normals else [])
    fragment = _SURFACE_FRAGMENT + (
        _POINT_NORMAL_FRAGMENT if point_normals else _FACET_NORMAL_FRAGMENT
    )
    return [("vertex", tag, code) for tag, code in vertex] + [
        ("fragment", tag, code) for tag, code in fragment
    ]


# VTK mixes a surface's edges into its colours before lighting (``emix`` is
# how much of this fragment is edge); a mirror replaces those colours, so the
# edges are mixed in again on top of the reflection.
_EDGES = "\n  gl_FragData[0].rgb = mix(gl_FragData[0].rgb, edgeColor, emix * edgeOpacity);\n"


def _shade(env_expression: str, lit: bool, edges: bool = False) -> str:
    tail = _EDGES if edges else ""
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


@dataclasses.dataclass(frozen=True)
class ShaderVariant:
    """What a reflector's shader code depends on besides its method.

    Parameters
    ----------
    method : {"spheremap", "spheremap_vertex", "cubemap"}
    lit : bool, default: False
        Whether the surface's own lighting shows through (``reflectivity``
        below 1).  A pure mirror shows only its environment, so VTK's
        lighting code is left out of its fragment shader altogether
        (docs/performance.md, "the unlit mirror").
    point_normals : bool, default: True
        Whether VTK uploads point normals (:func:`surface_replacements`).
    edges : bool, default: False
        Whether the actor shows its edges (``show_edges=True``).
    """

    method: str
    lit: bool = False
    point_normals: bool = True
    edges: bool = False


def fragment_replacements(variant: ShaderVariant) -> list[tuple[str, str, str]]:
    """Shader replacements ``(stage, tag, code)`` for a reflection method.

    Parameters
    ----------
    variant : ShaderVariant

    Returns
    -------
    list of tuple of str
        ``stage`` is ``"vertex"``, ``"geometry"`` or ``"fragment"``; ``code``
        replaces the tag, and begins with the tag wherever VTK's own code for
        it stays.  :func:`surface_replacements` come first.
    """
    method, lit, edges = variant.method, variant.lit, variant.edges
    replacements = surface_replacements(point_normals=variant.point_normals)
    # VTK multiplies by a texture at //VTK::TCoord::Impl; the reflector's
    # texture is applied here instead, so that step is dropped.
    replacements += [("fragment", "//VTK::TCoord::Impl", "")]
    # VTK's lighting stays only where it is mixed in.
    lighting = "//VTK::Light::Impl\n" if lit else ""
    if method in ("spheremap", "cubemap"):
        lookup, coords = (
            (_SPHEREMAP_LOOKUP, "pvenvmapSphereMap(pvenvmapR)")
            if method == "spheremap"
            else (cube_lookup_glsl(), "pvenvmapCubeMap(pvenvmapR)")
        )
        replacements += [
            ("fragment", "//VTK::Light::Dec", "//VTK::Light::Dec\n" + lookup),
            (
                "fragment",
                "//VTK::Light::Impl",
                lighting
                + _VIEW_AND_REFLECT
                + _shade(f"texture(pvenvmapTexture, {coords}).rgb", lit, edges),
            ),
        ]
    elif method == "spheremap_vertex":
        if not variant.point_normals:
            raise ValueError(
                "method 'spheremap_vertex' computes its coordinates per vertex and needs "
                "point normals: use smooth shading (smooth_shading=True) or a per-fragment method"
            )
        # The seed's per-vertex texgen: coordinates made per vertex and
        # interpolated, as GL_SPHERE_MAP texgen does.
        replacements += [
            (
                "vertex",
                "//VTK::Light::Dec",
                "//VTK::Light::Dec\nout vec2 pvenvmapSTVSOutput;\n" + _SPHEREMAP_LOOKUP,
            ),
            (
                "vertex",
                "//VTK::Light::Impl",
                """//VTK::Light::Impl
  {
    vec3 pvenvmapView = pvenvmapParallel == 1 ? vec3(0.0, 0.0, -1.0)
                                              : normalize(vertexVCVSOutput.xyz);
    vec3 pvenvmapN = normalize(normalVCVSOutput);
    pvenvmapSTVSOutput =
        pvenvmapSphereMap(pvenvmapEyeToMap * reflect(pvenvmapView, pvenvmapN));
  }
""",
            ),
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
            (
                "fragment",
                "//VTK::Light::Dec",
                "//VTK::Light::Dec\nin vec2 pvenvmapSTVSOutput;\n",
            ),
            (
                "fragment",
                "//VTK::Light::Impl",
                lighting + _shade("texture(pvenvmapTexture, pvenvmapSTVSOutput).rgb", lit, edges),
            ),
        ]
    else:
        raise ValueError(f"no shader for method {method!r}")
    return replacements


_UNIFORMS = ("pvenvmapEyeToMap", "pvenvmapParallel", "pvenvmapReflectivity", "pvenvmapScale")


def install(actor, variant: ShaderVariant) -> None:
    """Install a variant's shader replacements on ``actor`` (:func:`fragment_replacements`).

    Raises before changing anything if the variant cannot be drawn.
    """
    replacements = fragment_replacements(variant)
    shader_property = actor.GetShaderProperty()
    add = {
        "vertex": shader_property.AddVertexShaderReplacement,
        "geometry": shader_property.AddGeometryShaderReplacement,
        "fragment": shader_property.AddFragmentShaderReplacement,
    }
    for stage, tag, code in replacements:
        add[stage](tag, True, code, False)


def uninstall(actor, variant: ShaderVariant) -> None:
    """Remove what :func:`install` added for ``variant``, uniforms included."""
    shader_property = actor.GetShaderProperty()
    clear = {
        "vertex": shader_property.ClearVertexShaderReplacement,
        "geometry": shader_property.ClearGeometryShaderReplacement,
        "fragment": shader_property.ClearFragmentShaderReplacement,
    }
    for stage, tag, _ in fragment_replacements(variant):
        clear[stage](tag, True)
    for uniforms in (
        shader_property.GetFragmentCustomUniforms(),
        shader_property.GetVertexCustomUniforms(),
    ):
        for name in _UNIFORMS:
            uniforms.RemoveUniform(name)


def set_uniforms(actor, *, eye_to_map, parallel: bool, reflectivity: float, scale: float) -> None:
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

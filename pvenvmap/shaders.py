"""Stage 3: GLSL that textures a reflector with its environment.

Each method is a set of shader replacements on the reflector's
``vtkOpenGLShaderProperty``.  All of them compute the eye-space reflection
``r = reflect(view, normal)`` and rotate it with ``pvenvmapEyeToMap`` into
the frame the map was captured in; that rotation is what lets a map that is
not recaptured every frame (the cube map, or policies other than ``"auto"``)
still face the right way.
"""

from __future__ import annotations

import numpy as np

from . import cube

TEXTURE_NAME = "pvenvmapTexture"

# VTK declares ``uniform sampler2D pvenvmapTexture`` itself, because the
# texture is set on the property under that name.
_COMMON_UNIFORMS = ""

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


def _mix(env_expression: str) -> str:
    return f"""
  vec3 pvenvmapEnv = {env_expression};
  gl_FragData[0].rgb = mix(gl_FragData[0].rgb, pvenvmapEnv, pvenvmapReflectivity);
"""


def fragment_replacements(method: str) -> list[tuple[str, str, str]]:
    """Shader replacements ``(stage, tag, code)`` for a reflection method.

    Parameters
    ----------
    method : {"spheremap", "spheremap_vertex", "cubemap"}

    Returns
    -------
    list of tuple of str
        ``stage`` is ``"vertex"`` or ``"fragment"``; each tag keeps its own
        VTK code in front of the added code.
    """
    # VTK multiplies by a texture at //VTK::TCoord::Impl; the reflector's
    # texture is applied here instead, so that step is dropped.
    replacements = [("fragment", "//VTK::TCoord::Impl", "")]
    if method == "spheremap":
        replacements += [
            ("fragment", "//VTK::Light::Dec", _COMMON_UNIFORMS + _SPHEREMAP_LOOKUP),
            (
                "fragment",
                "//VTK::Light::Impl",
                _VIEW_AND_REFLECT
                + _mix("texture(pvenvmapTexture, pvenvmapSphereMap(pvenvmapR)).rgb"),
            ),
        ]
    elif method == "cubemap":
        replacements += [
            ("fragment", "//VTK::Light::Dec", _COMMON_UNIFORMS + cube_lookup_glsl()),
            (
                "fragment",
                "//VTK::Light::Impl",
                _VIEW_AND_REFLECT
                + _mix("texture(pvenvmapTexture, pvenvmapCubeMap(pvenvmapR)).rgb"),
            ),
        ]
    elif method == "spheremap_vertex":
        # The seed's per-vertex texgen: coordinates made per vertex and
        # interpolated, as GL_SPHERE_MAP texgen does.
        replacements += [
            ("vertex", "//VTK::Normal::Dec", "out vec2 pvenvmapST;\n" + _SPHEREMAP_LOOKUP),
            (
                "vertex",
                "//VTK::Light::Impl",
                """
  {
    vec4 pvenvmapVC = MCVCMatrix * vertexMC;
    vec3 pvenvmapView = pvenvmapParallel == 1 ? vec3(0.0, 0.0, -1.0)
                                              : normalize(pvenvmapVC.xyz);
    vec3 pvenvmapN = normalize(normalMatrix * normalMC);
    pvenvmapST = pvenvmapSphereMap(pvenvmapEyeToMap * reflect(pvenvmapView, pvenvmapN));
  }
""",
            ),
            ("fragment", "//VTK::Light::Dec", _COMMON_UNIFORMS + "in vec2 pvenvmapST;\n"),
            (
                "fragment",
                "//VTK::Light::Impl",
                _mix("texture(pvenvmapTexture, pvenvmapST).rgb"),
            ),
        ]
    else:
        raise ValueError(f"no shader for method {method!r}")
    return replacements


def install(actor, method: str) -> None:
    """Install a method's shader replacements on ``actor``."""
    shader_property = actor.GetShaderProperty()
    for stage, tag, code in fragment_replacements(method):
        add = (
            shader_property.AddVertexShaderReplacement
            if stage == "vertex"
            else shader_property.AddFragmentShaderReplacement
        )
        add(tag, True, tag + "\n" + code if code else "", False)


def uninstall(actor, method: str) -> None:
    """Remove what :func:`install` added."""
    shader_property = actor.GetShaderProperty()
    for stage, tag, _ in fragment_replacements(method):
        if stage == "vertex":
            shader_property.ClearVertexShaderReplacement(tag, True)
        else:
            shader_property.ClearFragmentShaderReplacement(tag, True)
    for uniforms in (
        shader_property.GetFragmentCustomUniforms(),
        shader_property.GetVertexCustomUniforms(),
    ):
        for name in (
            "pvenvmapEyeToMap",
            "pvenvmapParallel",
            "pvenvmapReflectivity",
            "pvenvmapScale",
        ):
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

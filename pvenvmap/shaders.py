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


def _shade(env_expression: str, lit: bool) -> str:
    if not lit:
        return f"""
  gl_FragData[0] = vec4({env_expression}, opacity);
"""
    return f"""
  vec3 pvenvmapEnv = {env_expression};
  gl_FragData[0].rgb = mix(gl_FragData[0].rgb, pvenvmapEnv, pvenvmapReflectivity);
"""


def fragment_replacements(method: str, *, lit: bool = False) -> list[tuple[str, str, str]]:
    """Shader replacements ``(stage, tag, code)`` for a reflection method.

    Parameters
    ----------
    method : {"spheremap", "spheremap_vertex", "cubemap"}
    lit : bool, default: False
        Whether the surface's own lighting shows through (``reflectivity``
        below 1).  A pure mirror shows only its environment, so VTK's
        lighting code is left out of its fragment shader altogether: on
        llvmpipe the light kit's five lights cost a 640x480 frame with a
        215-px reflector 12 ms (140.4 against 127.9 ms, paired), computed
        only to be replaced by the reflection.

    Returns
    -------
    list of tuple of str
        ``stage`` is ``"vertex"`` or ``"fragment"``; ``code`` replaces the
        tag, and begins with the tag wherever VTK's own code for it stays.
    """
    # VTK multiplies by a texture at //VTK::TCoord::Impl; the reflector's
    # texture is applied here instead, so that step is dropped.
    replacements = [("fragment", "//VTK::TCoord::Impl", "")]
    # VTK's lighting stays only where it is mixed in; its normal stays
    # either way (the property's lighting is on so that VTK computes it).
    lighting = "//VTK::Light::Impl\n" if lit else ""
    if method == "spheremap":
        replacements += [
            ("fragment", "//VTK::Light::Dec", "//VTK::Light::Dec\n" + _SPHEREMAP_LOOKUP),
            (
                "fragment",
                "//VTK::Light::Impl",
                lighting
                + _VIEW_AND_REFLECT
                + _shade("texture(pvenvmapTexture, pvenvmapSphereMap(pvenvmapR)).rgb", lit),
            ),
        ]
    elif method == "cubemap":
        replacements += [
            ("fragment", "//VTK::Light::Dec", "//VTK::Light::Dec\n" + cube_lookup_glsl()),
            (
                "fragment",
                "//VTK::Light::Impl",
                lighting
                + _VIEW_AND_REFLECT
                + _shade("texture(pvenvmapTexture, pvenvmapCubeMap(pvenvmapR)).rgb", lit),
            ),
        ]
    elif method == "spheremap_vertex":
        # The seed's per-vertex texgen: coordinates made per vertex and
        # interpolated, as GL_SPHERE_MAP texgen does.
        replacements += [
            (
                "vertex",
                "//VTK::Normal::Dec",
                "//VTK::Normal::Dec\nout vec2 pvenvmapST;\n" + _SPHEREMAP_LOOKUP,
            ),
            (
                "vertex",
                "//VTK::Light::Impl",
                """//VTK::Light::Impl
  {
    vec4 pvenvmapVC = MCVCMatrix * vertexMC;
    vec3 pvenvmapView = pvenvmapParallel == 1 ? vec3(0.0, 0.0, -1.0)
                                              : normalize(pvenvmapVC.xyz);
    vec3 pvenvmapN = normalize(normalMatrix * normalMC);
    pvenvmapST = pvenvmapSphereMap(pvenvmapEyeToMap * reflect(pvenvmapView, pvenvmapN));
  }
""",
            ),
            ("fragment", "//VTK::Light::Dec", "//VTK::Light::Dec\nin vec2 pvenvmapST;\n"),
            (
                "fragment",
                "//VTK::Light::Impl",
                lighting + _shade("texture(pvenvmapTexture, pvenvmapST).rgb", lit),
            ),
        ]
    else:
        raise ValueError(f"no shader for method {method!r}")
    return replacements


def install(actor, method: str, *, lit: bool = False) -> None:
    """Install a method's shader replacements on ``actor`` (see :func:`fragment_replacements`)."""
    shader_property = actor.GetShaderProperty()
    for stage, tag, code in fragment_replacements(method, lit=lit):
        add = (
            shader_property.AddVertexShaderReplacement
            if stage == "vertex"
            else shader_property.AddFragmentShaderReplacement
        )
        add(tag, True, code, False)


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

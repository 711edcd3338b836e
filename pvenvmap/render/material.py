"""The reflector's PBR material in the mirror: Fresnel, roughness, irradiance and lights.

A reflector drawn with VTK's PBR model (``pbr=True``: metallic, roughness and base colour)
is shaded here as VTK's PBR shader shades it (vtkOpenGLPolyDataMapper, VTK 9.7), with the
live map in place of VTK's image-based-lighting textures:

- the environment's specular part is the map (GGX-convolved for a rough reflector,
  :mod:`pvenvmap.render.glossy`) weighted by Fresnel (Schlick with Lagarde's roughness
  term, VTK's multi-scatter compensation; the split-sum's scale and bias from Karis'
  analytic fit rather than VTK's lookup table);
- its diffuse part is the map's irradiance (a cosine-convolved atlas) times the base
  colour, as much as the metal and the Fresnel leave;
- the scene's lights add GGX highlights and Lambert diffuse, as VTK's light loop does, the
  highlight at least :data:`~pvenvmap.geometry.ggx.MIN_HIGHLIGHT_ROUGHNESS` rough so a
  perfect mirror still shows a light;
- in linear colour: the map decoded with ``c ** 2.2``, the result written with
  ``c ** (1 / 2.2)``, and the albedo VTK's own ``diffuseColor`` (the property's colour taken
  as linear, scalars and colour textures decoded), as VTK's PBR does.

A reflector not drawn as PBR keeps the ``reflectivity`` mix (:mod:`surface_shader`).
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import numpy as np

from ..geometry import ggx

if TYPE_CHECKING:
    from collections.abc import Sequence

    from vtkmodules.vtkRenderingCore import vtkActor, vtkLight

VTK_PBR = 3
"""``vtkProperty`` interpolation value of PBR shading."""

IRRADIANCE_TEXTURE = "pvenvmapIrradiance"

MAX_LIGHTS = 6
"""Lights taken into the highlights (PyVista's light kit has five)."""

_FLOATS_PER_LIGHT = 8  # vector (3), positional (1), colour (3), unused (1)

GLOSSY_FROM = 0.02
"""Roughness from which the map is GGX-convolved (below, the lobe is under a texel)."""


@dataclasses.dataclass(frozen=True)
class Material:
    """What of a reflector's ``vtkProperty`` shades its reflection.

    Attributes
    ----------
    pbr : bool
        Drawn with VTK's PBR model.
    metallic, roughness : float

    The base colour is not here: the shader reads VTK's own ``diffuseColor`` (the
    property's colour, or a reflector's scalars).
    """

    pbr: bool = False
    metallic: float = 1.0
    roughness: float = 0.0

    @classmethod
    def of(cls, actor: vtkActor) -> Material:
        """The material ``actor`` is drawn with now."""
        prop = actor.GetProperty()
        if prop.GetInterpolation() != VTK_PBR:
            return cls()
        return cls(
            pbr=True,
            metallic=float(np.clip(prop.GetMetallic(), 0.0, 1.0)),
            roughness=float(np.clip(prop.GetRoughness(), 0.0, 1.0)),
        )

    @property
    def glossy(self) -> bool:
        """Whether the map is to be convolved with the GGX lobe."""
        return self.pbr and self.roughness >= GLOSSY_FROM

    @property
    def face_size_cap(self) -> int:
        """The largest cube face the map needs (:func:`pvenvmap.geometry.ggx.face_size_for`)."""
        return ggx.face_size_for(self.roughness) if self.glossy else 1 << 30


# VTK declares the custom uniforms (set_uniforms) itself: pvenvmapMetallic,
# pvenvmapRoughness (float), pvenvmapLightCount (int), pvenvmapLights (float[MAX_LIGHTS * 8]).
PBR_DECLARATIONS = f"""
vec2 pvenvmapEnvBRDF(float roughness, float NdV)
{{
  // Karis' analytic fit of the split-sum's scale and bias ("Physically based shading on
  // mobile", 2014), in place of VTK's lookup table
  const vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
  const vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
  vec4 q = roughness * c0 + c1;
  float a004 = min(q.x * q.x, exp2(-9.28 * NdV)) * q.x + q.y;
  return vec2(a004 * -1.04 + q.z, a004 * 1.04 + q.w);
}}
vec3 pvenvmapPBR(vec3 env, vec3 irradiance, vec3 N, vec3 V, vec3 P, vec3 albedo)
{{
  // VTK's PBR (vtkOpenGLPolyDataMapper, vtkPBRFunctions.glsl), in linear colour
  const float PI = 3.14159265359;
  env = pow(env, vec3(2.2));
  irradiance = pow(irradiance, vec3(2.2));
  float metallic = pvenvmapMetallic;
  float roughness = pvenvmapRoughness;
  float NdV = clamp(dot(N, V), 1e-5, 1.0);
  vec3 F0 = mix(vec3({ggx.DIELECTRIC_F0}), albedo, metallic);
  float f90 = clamp(dot(F0, vec3(50.0 * 0.33)), 0.0, 1.0);
  vec3 F90 = mix(vec3(f90), vec3(1.0), metallic);
  vec2 brdf = pvenvmapEnvBRDF(roughness, NdV);
  vec3 diffuse = (1.0 - metallic) * (1.0 - {ggx.DIELECTRIC_F0}) * albedo;
  vec3 Fr = max(vec3(1.0 - roughness), F0) - F0;
  vec3 kS = F0 + Fr * pow(1.0 - NdV, 5.0);
  vec3 FssEss = kS * brdf.x + F90 * brdf.y;
  float Ems = 1.0 - (brdf.x + brdf.y);
  vec3 Favg = F0 + (1.0 - F0) / 21.0;
  vec3 FmsEms = Ems * FssEss * Favg / max(1.0 - Favg * Ems, vec3(1e-5));
  vec3 kD = diffuse * (1.0 - FssEss - FmsEms);
  vec3 color = FssEss * env + (FmsEms + kD) * irradiance;
  // the lights: VTK's loop, the highlight at least a little rough
  float hr = max(roughness, {ggx.MIN_HIGHLIGHT_ROUGHNESS});
  for (int i = 0; i < pvenvmapLightCount; ++i)
  {{
    int o = i * {_FLOATS_PER_LIGHT};
    vec3 vector = vec3(pvenvmapLights[o], pvenvmapLights[o + 1], pvenvmapLights[o + 2]);
    vec3 radiance = vec3(pvenvmapLights[o + 4], pvenvmapLights[o + 5], pvenvmapLights[o + 6]);
    vec3 L = pvenvmapLights[o + 3] > 0.5 ? normalize(vector - P) : normalize(vector);
    vec3 H = normalize(V + L);
    float HdL = clamp(dot(H, L), 1e-5, 1.0);
    float NdL = clamp(dot(N, L), 1e-5, 1.0);
    float NdH = clamp(dot(N, H), 1e-5, 1.0);
    float a = hr * hr;
    float a2 = a * a;
    float d = (NdH * a2 - NdH) * NdH + 1.0;
    float D = a2 / (PI * d * d);
    float ggxV = NdL * sqrt(a + NdV * (NdV - a * NdV));
    float ggxL = NdV * sqrt(a + NdL * (NdL - a * NdL));
    float Vis = 0.5 / (ggxV + ggxL);
    vec3 F = F0 + (F90 - F0) * pow(1.0 - HdL, 5.0);
    vec3 lightDiffuse = (1.0 - metallic) * (1.0 - F) * albedo / PI;
    color += radiance * (lightDiffuse + D * Vis * F) * NdL * step(0.0, dot(N, L));
  }}
  return pow(color, vec3(1.0 / 2.2));
}}
"""


def pbr_shade(env_expression: str, irradiance_expression: str) -> str:
    """GLSL that writes the fragment's colour with the PBR model, in the map's frame."""
    return f"""
  vec3 pvenvmapEnv = {env_expression};
  vec3 pvenvmapNormalMap = pvenvmapEyeToMap * normalize(normalVCVSOutput);
  vec3 pvenvmapViewMap = -(pvenvmapEyeToMap * pvenvmapView);
  vec3 pvenvmapPointMap = pvenvmapEyeToMap * vertexVC.xyz;
  // VTK's own diffuseColor is the albedo, as in its PBR code: the property's colour as it
  // is (VTK takes it as linear), scalars and colour textures decoded with c ** 2.2
  gl_FragData[0] = vec4(pvenvmapPBR(pvenvmapEnv, {irradiance_expression}, pvenvmapNormalMap,
                                    pvenvmapViewMap, pvenvmapPointMap, diffuseColor), opacity);
"""


UNIFORMS = (
    "pvenvmapMetallic",
    "pvenvmapRoughness",
    "pvenvmapLightCount",
    "pvenvmapLights",
)

IRRADIANCE_LOOKUP = f"texture({IRRADIANCE_TEXTURE}, pvenvmapCubeMap(pvenvmapNormalMap)).rgb"
"""The irradiance in the surface normal's direction (the map's atlas layout)."""


def light_floats(
    lights: Sequence[vtkLight], map_frame: np.ndarray, eye_position: np.ndarray
) -> tuple[int, list[float]]:
    """The lights as the shader reads them, in the map's frame relative to the eye.

    Parameters
    ----------
    lights : list of vtkLight
        World-space lights (``cube_capture.world_lights``).
    map_frame : (3, 3) float
        The map's frame (eye-to-world of the camera it was captured for, or identity).
    eye_position : (3,) float
        The position of the camera the reflector is drawn for (world).

    Returns
    -------
    count : int
    values : list of float
        :data:`MAX_LIGHTS` * 8 floats: the direction towards a directional light (or a
        positional light's position), whether it is positional, its colour times its
        intensity.
    """
    values: list[float] = []
    to_map = np.asarray(map_frame, dtype=float).T
    for light in list(lights)[:MAX_LIGHTS]:
        position = np.asarray(light.GetPosition(), dtype=float)
        if light.GetPositional():
            vector = to_map @ (position - np.asarray(eye_position, dtype=float))
        else:
            vector = to_map @ (position - np.asarray(light.GetFocalPoint(), dtype=float))
        colour = np.asarray(light.GetDiffuseColor(), dtype=float) * light.GetIntensity()
        values += [*vector, float(light.GetPositional()), *colour, 0.0]
    count = len(values) // _FLOATS_PER_LIGHT
    values += [0.0] * (MAX_LIGHTS * _FLOATS_PER_LIGHT - len(values))
    return count, values


def set_uniforms(actor: vtkActor, material: Material, count: int, values: list[float]) -> None:
    """Set the material's and the lights' uniforms on the fragment shader."""
    uniforms = actor.GetShaderProperty().GetFragmentCustomUniforms()
    uniforms.SetUniformf("pvenvmapMetallic", material.metallic)
    uniforms.SetUniformf("pvenvmapRoughness", material.roughness)
    uniforms.SetUniformi("pvenvmapLightCount", int(count))
    uniforms.SetUniform1fv("pvenvmapLights", len(values), values)

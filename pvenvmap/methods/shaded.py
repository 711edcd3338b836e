"""The part every method drawn through the reflector's own shader shares."""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ..render import material, surface_shader
from ..render.glossy import GlossyFilter
from ..render.material import Material
from ..render.surface_shader import ShaderVariant
from .base import Method

if TYPE_CHECKING:
    from collections.abc import Sequence

    from vtkmodules.vtkCommonDataModel import vtkDataSet
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer, vtkTexture

    from ..options import ReflectionOptions
    from ..render.framebuffers import RenderTarget


class ShadedMethod(Method):
    """A method that textures the reflector with its map through shader code.

    Subclasses give the map lookup (:meth:`lookup`) and the texture it reads
    (:meth:`map_texture`).  The shader variant (lighting mixed in or not,
    point or facet normals, edges) follows the actor and is reinstalled when
    it changes.
    """

    uniforms: ClassVar[tuple[str, ...]] = ()
    """The method's own custom uniforms (beyond the shared ones), removed with its shader."""

    shades_material: ClassVar[bool] = True
    """Whether a PBR reflector's material shades the reflection (:mod:`pvenvmap.render.material`):
    Fresnel, irradiance, highlights.  Every method blurs its map by a rough material's
    roughness (:meth:`shown_atlas`, or its own blur)."""

    def __init__(self, renderer: vtkRenderer, actor: vtkActor, options: ReflectionOptions) -> None:
        super().__init__(renderer, actor, options)
        self._code: list | None = None
        self._variant: ShaderVariant | None = None
        self.material = Material.of(actor)  # the actor's now (update_shading)
        self.glossy = GlossyFilter(self.window)

    @classmethod
    def lookup(cls, variant: ShaderVariant) -> list[tuple[str, str, str]]:
        """The method's replacements ``(stage, tag, code)`` for ``variant``.

        Raises
        ------
        ValueError
            The method cannot draw this variant.
        """
        raise NotImplementedError

    def map_texture(self) -> vtkTexture:
        """The ``vtkTexture`` the lookup samples."""
        raise NotImplementedError

    @property
    def variant(self) -> ShaderVariant | None:
        """The shader variant installed now."""
        return self._variant

    @property
    def reflectivity(self) -> float:
        """The ``pvenvmapReflectivity`` uniform (``surface_shader.mirror_reflectivity``)."""
        return surface_shader.mirror_reflectivity(self.actor, self.options.reflectivity)

    @property
    def lookup_scale(self) -> float:
        """The ``pvenvmapScale`` uniform: ``tan(fov / 2)`` of the map's faces."""
        return 1.0

    @classmethod
    def variant_for(
        cls,
        actor: vtkActor,
        data: vtkDataSet,
        options: ReflectionOptions,
        *,
        render_pass: bool = False,
    ) -> ShaderVariant:
        """The shader variant ``actor`` needs now (``render_pass``: whether its renderer
        draws through a render pass)."""
        reflectivity = surface_shader.mirror_reflectivity(actor, options.reflectivity)
        pbr = cls.shades_material and Material.of(actor).pbr
        return ShaderVariant.of(
            actor, data, lit=reflectivity < 1.0, pbr=pbr, render_pass=render_pass
        )

    def _variant_now(self, data: vtkDataSet) -> ShaderVariant:
        render_pass = self.renderer.GetPass() is not None
        return self.variant_for(self.actor, data, self.options, render_pass=render_pass)

    @classmethod
    def check(cls, actor: vtkActor, data: vtkDataSet, options: ReflectionOptions) -> None:
        cls.lookup(cls.variant_for(actor, data, options))

    def _code_for(self, variant: ShaderVariant) -> list:
        return surface_shader.replacements(variant, self.lookup(variant))

    def install(self, data: vtkDataSet) -> None:
        self._variant = self._variant_now(data)
        self._code = self._code_for(self._variant)
        surface_shader.install(self.actor, self._code)
        self.actor.GetProperty().SetTexture(surface_shader.TEXTURE_NAME, self.map_texture())
        self._bind_irradiance()
        parallel = bool(self.renderer.GetActiveCamera().GetParallelProjection())
        self._set_uniforms(np.eye(3), scale=1.0, parallel=parallel)
        # VTK declares a custom uniform once it has a value: the PBR code needs them all.
        count, values = material.light_floats([], np.eye(3), np.zeros(3))
        material.set_uniforms(self.actor, self.material, count, values)

    def update_shading(self, data: vtkDataSet) -> None:
        self.material = Material.of(self.actor)
        variant = self._variant_now(data)
        if variant != self._variant:
            code = self._code_for(variant)  # raises before the old code is removed
            self._variant = variant
            self._replace_code(code)
            self._bind_irradiance()

    def _bind_irradiance(self) -> None:
        """The irradiance atlas on the property while the PBR code samples it."""
        prop = self.actor.GetProperty()
        if self._variant is not None and self._variant.pbr:
            prop.SetTexture(material.IRRADIANCE_TEXTURE, self.glossy.irradiance_target.texture)
        else:
            prop.RemoveTexture(material.IRRADIANCE_TEXTURE)

    def prepare(self, background: Sequence[float]) -> None:
        # The irradiance is sampled before the first capture too (another reflector's).
        target = self.glossy.irradiance_target
        if target.size == (0, 0):
            target.ensure_size(1, 1)
            target.clear(background)

    @property
    def face_size_cap(self) -> int:
        return self.material.face_size_cap

    @property
    def map_key(self) -> tuple:
        # PBR on or off changes what a capture makes (the irradiance), a rough material
        # the blur
        material = self.material
        return (material.pbr, material.roughness if material.glossy else 0.0)

    def shown_atlas(
        self, atlas: RenderTarget, scale: float, *, destination: RenderTarget | None = None
    ) -> RenderTarget:
        """The atlas the reflection shows: ``atlas`` itself, or its GGX convolution for a
        rough material (into ``destination``, default the filter's own target); the
        irradiance the PBR shading samples is made from it too."""
        if self.material.glossy:
            atlas = self.glossy.filter(
                atlas, roughness=self.material.roughness, scale=scale, destination=destination
            )
        if self._variant is not None and self._variant.pbr:
            self.glossy.irradiance(atlas, scale=scale)
        return atlas

    def _replace_code(self, code: list) -> None:
        """Install ``code`` in place of the installed code, keeping the uniforms' values."""
        surface_shader.uninstall(self.actor, self._code, uniforms=False)
        surface_shader.install(self.actor, code)
        self._code = code

    def face_view(
        self, eye_to_map: np.ndarray, *, parallel: bool, eye_position: np.ndarray
    ) -> None:
        self._set_uniforms(eye_to_map, scale=self.lookup_scale, parallel=parallel)
        if self._variant is not None and self._variant.pbr:
            count, values = material.light_floats(self.scene_lights, self.map_frame, eye_position)
            material.set_uniforms(self.actor, self.material, count, values)

    def _set_uniforms(self, eye_to_map: np.ndarray, *, scale: float, parallel: bool) -> None:
        surface_shader.set_uniforms(
            self.actor,
            eye_to_map=eye_to_map,
            parallel=parallel,
            reflectivity=self.reflectivity,
            scale=scale,
        )

    def release(self) -> None:
        if self._code is not None:
            surface_shader.uninstall(self.actor, self._code)
            self._code = None
        shader_property = self.actor.GetShaderProperty()
        for stage in (
            shader_property.GetVertexCustomUniforms(),
            shader_property.GetFragmentCustomUniforms(),
        ):
            for name in (*self.uniforms, *material.UNIFORMS):
                stage.RemoveUniform(name)
        self.actor.GetProperty().RemoveTexture(surface_shader.TEXTURE_NAME)
        self.actor.GetProperty().RemoveTexture(material.IRRADIANCE_TEXTURE)
        self.glossy.release()
        super().release()

"""The part every method drawn through the reflector's own shader shares."""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ..render import surface_shader
from ..render.surface_shader import ShaderVariant
from .base import Method

if TYPE_CHECKING:
    from vtkmodules.vtkCommonDataModel import vtkDataSet
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer, vtkTexture

    from ..options import ReflectionOptions


class ShadedMethod(Method):
    """A method that textures the reflector with its map through shader code.

    Subclasses give the map lookup (:meth:`lookup`) and the texture it reads
    (:meth:`map_texture`).  The shader variant (lighting mixed in or not,
    point or facet normals, edges) follows the actor and is reinstalled when
    it changes.
    """

    uniforms: ClassVar[tuple[str, ...]] = ()
    """The method's own custom uniforms (beyond the shared ones), removed with its shader."""

    def __init__(self, renderer: vtkRenderer, actor: vtkActor, options: ReflectionOptions) -> None:
        super().__init__(renderer, actor, options)
        self._code: list | None = None
        self._variant: ShaderVariant | None = None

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
        cls, actor: vtkActor, data: vtkDataSet, options: ReflectionOptions
    ) -> ShaderVariant:
        """The shader variant ``actor`` needs now."""
        reflectivity = surface_shader.mirror_reflectivity(actor, options.reflectivity)
        return ShaderVariant.of(actor, data, lit=reflectivity < 1.0)

    @classmethod
    def check(cls, actor: vtkActor, data: vtkDataSet, options: ReflectionOptions) -> None:
        cls.lookup(cls.variant_for(actor, data, options))

    def _code_for(self, variant: ShaderVariant) -> list:
        return surface_shader.replacements(variant, self.lookup(variant))

    def install(self, data: vtkDataSet) -> None:
        self._variant = self.variant_for(self.actor, data, self.options)
        self._code = self._code_for(self._variant)
        surface_shader.install(self.actor, self._code)
        self.actor.GetProperty().SetTexture(surface_shader.TEXTURE_NAME, self.map_texture())
        parallel = bool(self.renderer.GetActiveCamera().GetParallelProjection())
        self._set_uniforms(np.eye(3), scale=1.0, parallel=parallel)

    def update_shading(self, data: vtkDataSet) -> None:
        variant = self.variant_for(self.actor, data, self.options)
        if variant != self._variant:
            code = self._code_for(variant)  # raises before the old code is removed
            self._variant = variant
            self._replace_code(code)

    def _replace_code(self, code: list) -> None:
        """Install ``code`` in place of the installed code, keeping the uniforms' values."""
        surface_shader.uninstall(self.actor, self._code, uniforms=False)
        surface_shader.install(self.actor, code)
        self._code = code

    def face_view(
        self, eye_to_map: np.ndarray, *, parallel: bool, eye_position: np.ndarray
    ) -> None:
        self._set_uniforms(eye_to_map, scale=self.lookup_scale, parallel=parallel)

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
            for name in self.uniforms:
                stage.RemoveUniform(name)
        self.actor.GetProperty().RemoveTexture(surface_shader.TEXTURE_NAME)
        super().release()

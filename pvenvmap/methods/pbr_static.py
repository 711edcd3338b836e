"""``method="pbr_static"``, the baseline a PyVista user has today: VTK's own static
environment texture.

The scene is captured once from the reflector's centroid into the six faces
of an OpenGL cube map, read back to the CPU and handed to the renderer as
its image-based-lighting environment; the reflector is drawn with VTK's PBR
shading, metallic 1 and roughness 0.  It is what ``pv.Plotter.set_environment_texture``
plus ``pbr=True, metallic=1, roughness=0`` give, captured from the scene.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk

from ..geometry import cube
from ..render import vtk_classes as vtk
from .base import CaptureJob
from .cube_faces import CubeFacesMethod
from .registry import register

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


if TYPE_CHECKING:
    from vtkmodules.vtkCommonDataModel import vtkDataSet
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer

    from ..options import ReflectionOptions


# OpenGL cube-map faces in VTK's input order (+x, -x, +y, -y, +z, -z), with
# the image-up vectors that make a camera with right = forward x up produce
# the face as GL samples it (sc, tc per the GL spec, row 0 at t = 0).
GL_FACES = (
    ((1.0, 0.0, 0.0), (0.0, -1.0, 0.0)),
    ((-1.0, 0.0, 0.0), (0.0, -1.0, 0.0)),
    ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
    ((0.0, -1.0, 0.0), (0.0, 0.0, -1.0)),
    ((0.0, 0.0, 1.0), (0.0, -1.0, 0.0)),
    ((0.0, 0.0, -1.0), (0.0, -1.0, 0.0)),
)


# VTK's PBR shaders look the environment up with z negated (measured with
# the coloured-room test: +z and -z came out swapped, x and y right).  Each
# face is therefore captured looking along the mirrored direction, and the
# mirror's handedness is undone by flipping the face image left-right.
MIRROR = np.diag([1.0, 1.0, -1.0])


def gl_cube_frames() -> tuple[cube.FaceFrame, ...]:
    """World-space capture frames of VTK's PBR environment cube map."""
    frames = []
    for (forward, up), name in zip(GL_FACES, ("+x", "-x", "+y", "-y", "+z", "-z"), strict=True):
        f, u = MIRROR @ np.array(forward), MIRROR @ np.array(up)
        frames.append(cube.FaceFrame(name, f, u, np.cross(f, u)))
    return tuple(frames)


def split_atlas(atlas_bottom_up: np.ndarray) -> list[np.ndarray]:
    """The six (N, N, 3) faces of an atlas whose row 0 is its bottom."""
    n = atlas_bottom_up.shape[0] // cube.ATLAS_ROWS
    return [
        atlas_bottom_up[(i // 3) * n : (i // 3 + 1) * n, (i % 3) * n : (i % 3 + 1) * n]
        for i in range(6)
    ]


def cube_map_texture(faces: ArrayLike) -> vtk.vtkTexture:
    """A ``vtkTexture`` cube map from six bottom-up RGB faces in GL order."""
    texture = vtk.vtkTexture()
    texture.CubeMapOn()
    texture.MipmapOn()
    texture.InterpolateOn()
    texture.UseSRGBColorSpaceOff()
    for i, face in enumerate(faces):
        n = face.shape[0]
        image = vtk.vtkImageData()
        image.SetDimensions(n, n, 1)
        scalars = numpy_to_vtk(np.ascontiguousarray(face.reshape(-1, 3)), deep=True)
        image.GetPointData().SetScalars(scalars)
        texture.SetInputDataObject(i, image)
    return texture


class StaticEnvironment:
    """Install a captured cube map as a renderer's PBR environment."""

    def __init__(self, renderer: vtkRenderer, actor: vtkActor) -> None:
        self.renderer = renderer
        self.actor = actor
        prop = actor.GetProperty()
        self._saved = (
            prop.GetInterpolation(),
            prop.GetMetallic(),
            prop.GetRoughness(),
            renderer.GetUseImageBasedLighting(),
            renderer.GetEnvironmentTexture(),
            renderer.GetUseSphericalHarmonics(),
            prop.GetColor(),
        )
        # A mirror: metallic, smooth, and a white base colour (F0 = 1).
        prop.SetColor(1.0, 1.0, 1.0)
        prop.SetInterpolationToPBR()
        prop.SetMetallic(1.0)
        prop.SetRoughness(0.0)
        self.texture: vtk.vtkTexture | None = None

    def load(self, atlas_top_down: np.ndarray) -> None:
        """Install the faces of a GL-ordered atlas read back with ``read_rgb``."""
        faces = [face[:, ::-1] for face in split_atlas(atlas_top_down[::-1])]
        self.texture = cube_map_texture(faces)
        # A roughness-0 mirror reads only the prefiltered map's level 0 and the
        # BRDF table's roughness-0 row, and metallic 1 makes the irradiance
        # term vanish; VTK's defaults (256-px irradiance, 512-px table with
        # 1024 samples) would take over a minute on a software renderer.
        self.renderer.GetEnvMapPrefiltered().SetPrefilterLevels(1)
        self.renderer.GetEnvMapPrefiltered().SetPrefilterMaxSamples(1)
        self.renderer.GetEnvMapIrradiance().SetIrradianceSize(8)
        self.renderer.GetEnvMapIrradiance().SetIrradianceStep(0.5)
        self.renderer.GetEnvMapLookupTable().SetLUTSize(64)
        self.renderer.GetEnvMapLookupTable().SetLUTSamples(64)
        # Spherical harmonics are only computed from equirectangular images;
        # for a cube map VTK would warn and fall back to an irradiance map.
        self.renderer.UseSphericalHarmonicsOff()
        self.renderer.UseImageBasedLightingOn()
        # isSRGB=True makes the prefilter decode the 8-bit faces once, and
        # VTK's PBR output re-encodes: colours come back as captured (0.5 in,
        # 0.502 out).  Marking the texture itself sRGB as well decodes twice
        # (out = in ** 2.2); neither decodes, out = in ** (1 / 2.2).
        self.renderer.SetEnvironmentTexture(self.texture, True)

    def release(self) -> None:
        """Restore the property and the renderer's environment."""
        interpolation, metallic, roughness, ibl, environment, harmonics, color = self._saved
        prop = self.actor.GetProperty()
        prop.SetInterpolation(interpolation)
        prop.SetColor(color)
        prop.SetMetallic(metallic)
        prop.SetRoughness(roughness)
        self.renderer.SetUseImageBasedLighting(ibl)
        self.renderer.SetEnvironmentTexture(environment)
        self.renderer.SetUseSphericalHarmonics(harmonics)
        if self.texture is not None:
            self.texture.ReleaseGraphicsResources(self.renderer.GetRenderWindow())
            self.texture = None


@register
class StaticPBRMethod(CubeFacesMethod):
    """``method="pbr_static"``: VTK's PBR environment, captured once from the centroid.

    A plain cube map (no seam margin: VTK's lookup does not compensate for
    one), read back to the CPU once and never updated unless asked
    (:meth:`pvenvmap.DynamicReflection.request_update`).
    """

    name: ClassVar[str] = "pbr_static"
    live: ClassVar[bool] = False
    seam_margin: ClassVar[bool] = False

    def __init__(self, renderer: vtkRenderer, actor: vtkActor, options: ReflectionOptions) -> None:
        super().__init__(renderer, actor, options)
        self.static: StaticEnvironment | None = None

    def install(self, data: vtkDataSet) -> None:
        self.static = StaticEnvironment(self.renderer, self.actor)

    def frames(self, map_frame: np.ndarray) -> tuple[cube.FaceFrame, ...]:
        return gl_cube_frames()

    def finish(self, job: CaptureJob) -> None:
        self.static.load(self.capture.atlas.read_rgb())

    def release(self) -> None:
        if self.static is not None:
            self.static.release()
            self.static = None
        super().release()

"""What the captures draw behind the objects: the environment at infinity.

A capture renderer's background is one colour.  Everything else that lies behind the
objects is drawn by the captures as one ``vtkSkybox`` (``Sphere`` projection) holding a
latitude-longitude texture made on the CPU from a function of direction
(:mod:`pvenvmap.geometry.environment`), remade only when its source changes:

============================  ============================================================
source                        in the mirror
============================  ============================================================
``environment=`` a texture,   that cube map or equirectangular image, as a skybox of it
an image file                 shows it
``environment="studio"``      the built-in studio (``geometry.environment.studio_colour``)
a skybox actor in the scene   the skybox itself (an ordinary prop of the capture)
``set_environment_texture``   the environment texture, as VTK's PBR mirror shows it
``add_background_image``      the image as a panorama about the camera: its centre
                              straight ahead, its top edge straight up
a gradient background         a sky dome, top colour along the camera's view-up
nothing (``"auto"``)          the studio, where the reflection would show the solid
                              background alone (nothing else in the scene): a mirror is
                              never invisible
============================  ============================================================
"""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, NamedTuple

import numpy as np
import pyvista as pv

from ..geometry import environment, gradient_sky
from . import vtk_classes as vtk
from .actor_data import matrix_to_numpy

if TYPE_CHECKING:
    from collections.abc import Callable, Sequence

    from vtkmodules.vtkRenderingCore import vtkProp3D, vtkRenderer, vtkTexture


def environment_rotation(renderer: vtkRenderer) -> np.ndarray:
    """(3, 3) float: the renderer's environment rotation (world to the skybox's frame)."""
    matrix = renderer.GetEnvironmentRotationMatrix()
    return np.array([[matrix.GetElement(i, j) for j in range(3)] for i in range(3)])


def camera_frame(renderer: vtkRenderer) -> np.ndarray:
    """(3, 3) float: the camera's right, view-up and backward axes (rows, world, unit)."""
    view = matrix_to_numpy(renderer.GetActiveCamera().GetViewTransformMatrix())[:3, :3]
    return view / np.linalg.norm(view, axis=1, keepdims=True)


def camera_up(renderer: vtkRenderer) -> np.ndarray:
    """The camera's view-up, made orthogonal to its direction of projection (unit, world)."""
    return camera_frame(renderer)[1]


def gradient_key(renderer: vtkRenderer) -> tuple:
    """What of the background a capture shows: its colour, or the gradient and its up."""
    if not renderer.GetGradientBackground():
        return (tuple(renderer.GetBackground()),)
    return (
        tuple(renderer.GetBackground()),
        tuple(renderer.GetBackground2()),
        tuple(np.round(camera_up(renderer), 9)),
    )


def _image_rgb(image) -> np.ndarray:
    """(h, w, 3) float in [0, 1] of a ``vtkImageData``'s active scalars, row 0 first."""
    data = pv.wrap(image)
    scalars = data.active_scalars
    if scalars is None:
        scalars = data.point_data[data.point_data.keys()[0]]
    width, height = data.dimensions[:2]
    values = np.asarray(scalars, dtype=float).reshape(height, width, -1)
    if values.shape[2] < 3:
        values = np.repeat(values[:, :, :1], 3, axis=2)
    scale = 255.0 if np.asarray(scalars).dtype == np.uint8 or values.max() > 1.0 else 1.0
    return values[:, :, :3] / scale


def texture_colour(
    texture: vtkTexture, rotation: np.ndarray, *, as_pbr: bool, srgb: bool = True
) -> Callable[[np.ndarray], np.ndarray]:
    """Direction to colour of a texture: a cube map, or an equirectangular image.

    Parameters
    ----------
    texture : vtkTexture
    rotation : (3, 3) float
        The renderer's environment rotation.
    as_pbr : bool
        As VTK's PBR mirror shows the texture (``set_environment_texture``), else as a
        ``vtkSkybox`` of it does (``environment=``).  Both read a PyVista cube map at the
        rotated direction with ``z`` turned round (in the terms of
        :func:`~pvenvmap.geometry.environment.sample_cube_faces`).  VTK's PBR shades in
        linear colour and writes ``c ** (1 / 2.2)``: a texture not given as sRGB
        (``srgb``; PyVista's ``is_srgb=False``, its default) shows lighter in a PBR
        mirror than in a skybox.
    srgb : bool, default: True
    """
    gamma = 1.0 / 2.2 if as_pbr and not srgb else 1.0
    # The images are read when the function is called: a source is chosen every frame,
    # its skybox made only when its key changes (a large texture takes tens of ms).
    if texture.GetCubeMap():
        to_map = np.diag([1.0, 1.0, -1.0]) @ rotation

        def cube_colour(d):
            # One face per input port, each as VTK uploads it (PyVista flips them for GL).
            faces = [_image_rgb(texture.GetInputDataObject(i, 0)) ** gamma for i in range(6)]
            return environment.sample_cube_faces(faces, np.asarray(d) @ to_map.T)

        return cube_colour
    return lambda d: environment.sample_lat_long(
        _image_rgb(texture.GetInput()) ** gamma, d, rotation
    )


def _texture_key(texture: vtkTexture) -> tuple:
    inputs = [texture.GetInputDataObject(i, 0) for i in range(6 if texture.GetCubeMap() else 1)]
    return (texture.__this__, texture.GetMTime(), *(i.GetMTime() for i in inputs if i))


def background_image(renderer: vtkRenderer):
    """The ``vtkImageData`` of PyVista's ``add_background_image`` behind ``renderer``, or None.

    PyVista draws it with a renderer of its own in layer 0 of the same window and viewport,
    holding one ``vtkImageActor``.
    """
    window = renderer.GetRenderWindow()
    if window is None:
        return None
    renderers = window.GetRenderers()
    for i in range(renderers.GetNumberOfItems()):
        other = renderers.GetItemAsObject(i)
        if other is renderer or other.GetLayer() >= renderer.GetLayer():
            continue
        if tuple(other.GetViewport()) != tuple(renderer.GetViewport()):
            continue
        props = other.GetViewProps()
        for j in range(props.GetNumberOfItems()):
            prop = props.GetItemAsObject(j)
            if prop.IsA("vtkImageActor") and prop.GetVisibility() and prop.GetInput() is not None:
                return prop.GetInput()
    return None


def panorama_colour(image, frame: np.ndarray):
    """Direction to colour of an image (``vtkImageData``, read when called) wrapped round
    the camera as an equirectangular panorama: its centre along the direction of
    projection, its top edge straight up."""
    right, up, back = frame
    # A lat-long frame whose longitude 0 is straight ahead and whose pole is the view-up.
    rotation = np.array([-back, up, right])
    return lambda d: environment.sample_lat_long(_image_rgb(image), d, rotation)


def _nearest_axis(vector: np.ndarray) -> np.ndarray:
    axis = np.zeros(3)
    i = int(np.argmax(np.abs(vector)))
    axis[i] = np.sign(vector[i]) or 1.0
    return axis


def studio_frame(renderer: vtkRenderer) -> tuple[np.ndarray, np.ndarray]:
    """The studio's up and front: the world axes nearest the camera's view-up and its
    direction towards the viewer (fixed in the world: the studio does not turn with the
    camera, as a room would not)."""
    _, up, back = camera_frame(renderer)
    up_axis = _nearest_axis(up)
    back = back - (back @ up_axis) * up_axis
    if np.linalg.norm(back) < 1e-9:  # looking straight along the axis: any front will do
        back = np.roll(up_axis, 1)
    front = _nearest_axis(back)
    return up_axis, front


class Source(NamedTuple):
    """What the backdrop shows and why (``name`` appears in a reflection's reason)."""

    name: str
    key: tuple
    colour: Callable[[np.ndarray], np.ndarray] | None


def choose_source(
    renderer: vtkRenderer, props: Sequence[vtkProp3D], option, studio_axes=None
) -> Source | None:
    """The backdrop's source for ``renderer`` now (None: the solid background colour, or a
    skybox among ``props`` that draws itself).

    Parameters
    ----------
    renderer : vtkRenderer
        The main view's renderer.
    props : list of vtkProp3D
        What the capture draws.
    option : str or vtkTexture
        The ``environment=`` option (a file name is already a texture here).
    studio_axes : tuple of (3,) float, optional
        The studio's up and front once chosen (:func:`studio_frame`).
    """
    rotation = environment_rotation(renderer)
    if not isinstance(option, str):
        key = ("texture", _texture_key(option), tuple(rotation.ravel()))
        colour = texture_colour(option, rotation, as_pbr=False)
        return Source("the environment= texture", key, colour)
    if option == "studio" or (option == "auto" and not props and _plain(renderer)):
        up, front = studio_axes if studio_axes is not None else studio_frame(renderer)
        why = (
            "the built-in studio (environment='studio')"
            if option == "studio"
            else "the built-in studio: nothing else is there to reflect (environment='scene' "
            "turns it off)"
        )
        key = ("studio", tuple(up), tuple(front), tuple(rotation.ravel()))
        return Source(why, key, lambda d: environment.studio_colour(d, up, front))
    if any(p.IsA("vtkSkybox") for p in props):
        return None
    texture = renderer.GetEnvironmentTexture()
    if texture is not None and renderer.GetUseImageBasedLighting():
        # PyVista's is_srgb reaches VTK's prefilter, not the texture.
        srgb = bool(renderer.GetEnvMapPrefiltered().GetConvertToLinear())
        key = ("environment", _texture_key(texture), tuple(rotation.ravel()), srgb)
        colour = texture_colour(texture, rotation, as_pbr=True, srgb=srgb)
        return Source("the environment texture", key, colour)
    image = background_image(renderer)
    if image is not None:
        frame = camera_frame(renderer)
        key = ("image", image.__this__, image.GetMTime(), tuple(np.round(frame, 9).ravel()))
        return Source("the background image", key, panorama_colour(image, frame))
    if renderer.GetGradientBackground():
        bottom, top = renderer.GetBackground(), renderer.GetBackground2()
        up = camera_up(renderer)
        key = ("gradient", *gradient_key(renderer), tuple(rotation.ravel()))
        return Source(
            "the gradient background", key, lambda d: gradient_sky.sky_colour(d, bottom, top, up)
        )
    return None


def _plain(renderer: vtkRenderer) -> bool:
    """Whether the main view shows a solid background alone behind the objects."""
    return not (
        renderer.GetGradientBackground()
        or (renderer.GetEnvironmentTexture() is not None and renderer.GetUseImageBasedLighting())
        or background_image(renderer) is not None
    )


def load_environment(value):
    """The ``environment=`` option as the backdrop uses it: a name, or a ``vtkTexture``
    (an image file is read here, so that a bad one fails where it is given).

    Raises
    ------
    FileNotFoundError
        No such image file.
    ValueError
        The file is not an image (read with imageio, as PyVista's own image
        functions do; VTK's readers would print errors first).
    """
    if isinstance(value, (str, os.PathLike)) and str(value) not in ("auto", "scene", "studio"):
        import imageio.v3 as imageio  # here: most scripts never name an image file

        path = os.fspath(value)
        if not os.path.isfile(path):
            raise FileNotFoundError(f"environment image file {path!r} does not exist")
        try:
            image = np.asarray(imageio.imread(path))
        except Exception as error:  # imageio's plugins raise several kinds
            raise ValueError(
                f"environment image file {path!r} could not be read as an image: {error}"
            ) from error
        if image.ndim == 2:
            image = np.repeat(image[:, :, None], 3, axis=2)
        if image.ndim != 3 or image.shape[2] < 3:
            raise ValueError(f"environment image file {path!r} is not an RGB image")
        if image.dtype != np.uint8:
            top = float(image.max()) or 1.0
            image = np.clip(np.round(image.astype(float) / top * 255.0), 0, 255)
        return pv.Texture(np.ascontiguousarray(image[:, :, :3].astype(np.uint8)))
    return value


class Backdrop:
    """The skybox the captures of one reflection draw behind the objects.

    Parameters
    ----------
    option : str or vtkTexture
        The ``environment=`` option, after :func:`load_environment`.
    """

    def __init__(self, option) -> None:
        self.option = option
        self.texture = vtk.vtkTexture()
        self.texture.InterpolateOn()
        self.texture.RepeatOn()  # longitude wraps
        self.texture.MipmapOff()
        self.actor = vtk.vtkSkybox()
        self.actor.SetProjectionToSphere()
        self.actor.SetTexture(self.texture)
        self.source: Source | None = None
        self._made_key = None
        self._studio_axes = None

    def update(self, renderer: vtkRenderer, props: Sequence[vtkProp3D]) -> tuple:
        """Choose the source for this frame; return what the captures show of the
        background (part of the scene key): its colour, and the source's key."""
        self.source = choose_source(renderer, props, self.option, self._studio_axes)
        if self.source is not None and self.source.key[0] == "studio":
            self._studio_axes = (np.array(self.source.key[1]), np.array(self.source.key[2]))
        colour = tuple(renderer.GetBackground())
        return (colour,) if self.source is None else (colour, *self.source.key)

    def actor_for_capture(self, renderer: vtkRenderer):
        """The skybox for the source :meth:`update` chose, or None."""
        if self.source is None:
            return None
        if self.source.key != self._made_key:
            image = environment.lat_long_image(self.source.colour, environment_rotation(renderer))
            height, width, _ = image.shape
            data = pv.ImageData(dimensions=(width, height, 1))
            data.point_data["rgb"] = image.reshape(-1, 3)
            self.texture.SetInputData(data)
            self.texture.Modified()
            self._made_key = self.source.key
        return self.actor

    def release(self, window) -> None:
        """Free its GPU resources (the context must still exist)."""
        self.actor.ReleaseGraphicsResources(window)

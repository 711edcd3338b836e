"""The ``dynamic_reflection=`` options and their validation."""

from __future__ import annotations

import dataclasses
import os
from typing import Any

from . import methods

UPDATE_POLICIES = ("auto", "always", "once", "manual")

MIN_RESOLUTION = 8
MAX_RESOLUTION = 4096


@dataclasses.dataclass(frozen=True)
class ReflectionOptions:
    """Options of one dynamic reflection.

    Parameters
    ----------
    method : str, default: "auto"
        ``"auto"`` chooses for the reflector and the scene, and chooses again
        when they change (:mod:`pvenvmap.methods.auto`; the choice and its
        reason are ``plotter.reflections[actor].method.name`` and ``.reason``):
        ``"planar"`` for a flat mesh, ``"localized"`` when objects are near or
        the reflector is concave, the seed's ``"spheremap"`` when everything
        is far.  By name: ``"spheremap"`` (the seed's three stages, looked up
        per fragment), ``"spheremap_vertex"`` (the seed's per-vertex texgen),
        ``"cubemap"`` (the six faces looked up per fragment with
        ``reflect()``; view-independent, so turning the camera does not
        recapture), ``"pbr_static"`` (the baseline: VTK's own PBR
        environment texture, metallic 1, roughness 0, captured once from the
        centroid and never updated), ``"planar"`` (an exact mirror for a flat
        mesh: the scene rendered from the mirrored camera) or
        ``"localized"`` (a cube map with distances, searched along each
        fragment's own ray: near objects in the right place).
    resolution : int or "auto", default: "auto"
        Cube-face edge in pixels.  ``"auto"`` follows the reflector's size on
        screen (half its diameter in pixels, as a power of two from 32 to
        512).  Any size renders, larger than the window too (memory is the
        limit: 1024-px faces take a 3072x2048 colour and depth atlas).  For
        ``"planar"`` it caps the edge of the mirrored view's texture
        (``"auto"``: the mirror's footprint on screen, at 1:1).
    update : str, default: "auto"
        ``"auto"``: recapture only when something the reflection shows has
        changed; ``"always"``: every frame; ``"once"``: first frame only;
        ``"manual"``: only after :meth:`DynamicReflection.request_update`.
    faces_per_frame : int, default: 6
        Time slicing: at most this many faces are re-rendered per frame, so a
        full update takes ``ceil(6 / faces_per_frame)`` frames.
    reflectivity : float, default: 1.0
        1 is a perfect mirror (the actor's own lighting is then left out of
        its shader: it would not show); below 1 blends in its lit colour.
    seam_fix : bool, default: True
        Widen each face's field of view by one texel per side and compensate
        the texture coordinates (the seed's fix for seams between faces).
    decimate : bool, default: True
        In the capture, draw environment actors that carry far more
        triangles than a face can show as cached decimated proxies, and skip
        actors under a pixel (:mod:`pvenvmap.render.proxies`).
    subdivisions : int or "auto", default: "auto"
        Quads along each cube-face edge of the disc mesh.  The disc's linear
        interpolation errs by at most about 0.23 degrees below 150 degrees
        from the view axis at 32, 0.9 at 16 (error falls as 1/n^2).
        ``"auto"`` picks the coarsest mesh whose error stays under half a
        texel of the face or of the sphere map, whichever is coarser
        (:func:`pvenvmap.geometry.sizing.auto_subdivisions`: 17 for 64-px faces,
        33 for 256, 46 for 512; 23 for 256-px faces shown through a 256-px
        map).
    environment : str, path or pyvista.Texture, default: "auto"
        What the mirror shows behind the objects (:mod:`pvenvmap.render.backdrop`).
        ``"scene"``: what the main view has there (a skybox actor, the environment
        texture of ``set_environment_texture``, a background image, a gradient, or
        the solid background colour).  ``"studio"``: a built-in studio, a grey room
        with soft area lights, fixed in the world.  A ``pyvista.Texture`` (a cube map,
        or an equirectangular image) or an image file name: that environment.
        ``"auto"`` is ``"scene"``, but the studio where the mirror would otherwise
        reflect nothing but a solid background (no other object in the scene): a
        mirror of a uniform colour would not be seen at all.  ``reason`` says which.

    Examples
    --------
    >>> import pyvista as pv
    >>> import pvenvmap
    >>> options = pvenvmap.ReflectionOptions(method="cubemap", resolution=128)
    >>> options.update, options.faces_per_frame
    ('auto', 6)
    >>> pl = pv.Plotter(off_screen=True)
    >>> _ = pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    >>> mirror = pl.add_mesh(pv.Sphere(), dynamic_reflection=options)
    >>> pl.reflections[mirror].options.resolution
    128
    >>> pl.close()

    A bad value is refused with a message that names it:

    >>> pvenvmap.ReflectionOptions(resolution=3)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: dynamic_reflection option 'resolution' must be an int from 8 to 4096 ..., got 3
    """

    method: str = "auto"
    resolution: int | str = "auto"
    update: str = "auto"
    faces_per_frame: int = 6
    reflectivity: float = 1.0
    seam_fix: bool = True
    decimate: bool = True
    subdivisions: int | str = "auto"
    environment: Any = "auto"

    def __post_init__(self) -> None:
        _check_choice("method", self.method, ("auto", *methods.names()))
        _check_choice("update", self.update, UPDATE_POLICIES)
        if self.resolution != "auto":
            _check_int(
                "resolution", self.resolution, MIN_RESOLUTION, MAX_RESOLUTION, extra='or "auto"'
            )
        _check_int("faces_per_frame", self.faces_per_frame, 1, 6)
        if self.subdivisions != "auto":
            _check_int("subdivisions", self.subdivisions, 1, 256, extra='or "auto"')
        if isinstance(self.reflectivity, bool) or not isinstance(self.reflectivity, (int, float)):
            raise TypeError(
                f"dynamic_reflection option 'reflectivity' must be a number in [0, 1], "
                f"got {type(self.reflectivity).__name__}"
            )
        if not 0.0 <= float(self.reflectivity) <= 1.0:
            raise ValueError(
                "dynamic_reflection option 'reflectivity' must be in [0, 1], "
                f"got {self.reflectivity!r}"
            )
        _check_environment(self.environment)
        for name in ("seam_fix", "decimate"):
            if not isinstance(getattr(self, name), bool):
                raise TypeError(
                    f"dynamic_reflection option {name!r} must be a bool, "
                    f"got {type(getattr(self, name)).__name__}"
                )


ENVIRONMENTS = ("auto", "scene", "studio")


def _check_environment(value: Any) -> None:
    if isinstance(value, str) and value in ENVIRONMENTS:
        return
    if isinstance(value, (str, os.PathLike)):
        if not os.path.isfile(os.fspath(value)):
            raise FileNotFoundError(
                f"dynamic_reflection option 'environment' must be one of {ENVIRONMENTS}, a "
                f"texture or an image file; no file {os.fspath(value)!r}"
            )
        return
    if hasattr(value, "IsA") and value.IsA("vtkTexture"):
        if value.GetCubeMap() or value.GetInput() is not None:
            return
        raise ValueError("dynamic_reflection option 'environment' is a texture with no image")
    raise TypeError(
        f"dynamic_reflection option 'environment' must be one of {ENVIRONMENTS}, a "
        f"pyvista.Texture or an image file name, got {type(value).__name__}"
    )


def _check_choice(name: str, value: Any, allowed) -> None:
    if not isinstance(value, str):
        raise TypeError(
            f"dynamic_reflection option {name!r} must be a str, one of {allowed}, "
            f"got {type(value).__name__}"
        )
    if value not in allowed:
        raise ValueError(
            f"dynamic_reflection option {name!r} must be one of {allowed}, got {value!r}"
        )


def _check_int(name: str, value: Any, low: int, high: int, extra: str = "") -> None:
    allowed = f"an int from {low} to {high}" + (f" {extra}" if extra else "")
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(
            f"dynamic_reflection option {name!r} must be {allowed}, "
            f"got {type(value).__name__} {value!r}"
        )
    if not low <= value <= high:
        raise ValueError(f"dynamic_reflection option {name!r} must be {allowed}, got {value!r}")


def parse_options(value: Any) -> ReflectionOptions | None:
    """Turn a ``dynamic_reflection=`` value into options.

    Parameters
    ----------
    value : bool, dict or ReflectionOptions
        ``False``/``None``: no reflection; ``True``: defaults; a dict: the
        :class:`ReflectionOptions` fields to change.

    Returns
    -------
    ReflectionOptions or None

    Examples
    --------
    >>> from pvenvmap.options import parse_options
    >>> parse_options({"resolution": 128}).resolution
    128
    >>> parse_options(False) is None
    True
    """
    if value is None or value is False:
        return None
    if value is True:
        return ReflectionOptions()
    if isinstance(value, ReflectionOptions):
        return value
    if isinstance(value, dict):
        fields = {f.name for f in dataclasses.fields(ReflectionOptions)}
        unknown = sorted(set(value) - fields)
        if unknown:
            raise ValueError(
                f"unknown dynamic_reflection option(s) {unknown}; allowed: {sorted(fields)}"
            )
        return ReflectionOptions(**value)
    raise TypeError(
        "dynamic_reflection must be a bool, a dict of options or ReflectionOptions, "
        f"got {type(value).__name__}"
    )

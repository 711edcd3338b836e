"""A ray-traced truth for a PyVista scene (trimesh; Embree where installed).

:func:`scene_from_plotter` turns a plotter's actors into world-space
triangle meshes with their unlit colours (solid colours, scalars through
their lookup tables, RGB scalars and textures).  :func:`render_truth` traces
primary rays from the plotter's camera, pixel-aligned with VTK's image, and
at a reflector follows the mirror direction about the interpolated normal:

- ``mode="surface"``: from the surface point, the true mirror with parallax
  and the self-reflections of concave reflectors;
- ``mode="centroid"``: from the reflector's centroid with the reflector
  itself hidden, what an ideal environment map can show.

A reflector drawn with VTK's PBR model reflects with its material: Fresnel, and for a
rough one the GGX lobe, sampled by Monte Carlo (:mod:`pvenvmap.truth.glossy`).

Lighting is not modelled: compare against scenes whose environment is
unlit (``lighting=False``), as the tests and the chart do.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import trimesh
from vtkmodules.util.numpy_support import vtk_to_numpy

from ..geometry import camera_rays, ggx, spheremap
from . import glossy, ray_mesh

if TYPE_CHECKING:
    import pyvista as pv
    from numpy.typing import ArrayLike
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer


@dataclass
class SceneMesh:
    """One actor, in world coordinates.

    Attributes
    ----------
    vertices : (v, 3) float
    faces : (f, 3) int
    normals : (v, 3) float
        Point normals, for reflectors.
    point_colors : (v, 3) float or None
        Interpolated over triangles when set.
    face_colors : (f, 3) float or None
    texture : (h, w, 3) float or None
        With ``tcoords``; sampled bilinearly, row 0 at the bottom.
    tcoords : (v, 2) float or None
    interpolate_texture : bool
        Bilinear (True) or nearest lookups, as the VTK texture does.
    color : (3,) float
        Solid colour when nothing above is set.
    reflector : bool
    roughness : float
        A PBR reflector's roughness (its reflection is then glossy, :mod:`glossy`).
    f0 : (3,) float or None
        A PBR reflector's linear normal-incidence reflectance; None: a perfect mirror.
    """

    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray
    point_colors: np.ndarray | None = None
    face_colors: np.ndarray | None = None
    texture: np.ndarray | None = None
    tcoords: np.ndarray | None = None
    interpolate_texture: bool = True
    color: np.ndarray = field(default_factory=lambda: np.ones(3))
    reflector: bool = False
    roughness: float = 0.0
    f0: np.ndarray | None = None

    @property
    def centroid(self) -> np.ndarray:
        """Centre of the bounds, as the capture uses."""
        return 0.5 * (self.vertices.min(axis=0) + self.vertices.max(axis=0))

    def colors_at(self, triangle: ArrayLike, points: ArrayLike) -> np.ndarray:
        """Unlit colour at hit points on given triangles."""
        if self.face_colors is not None:
            return self.face_colors[triangle]
        if self.point_colors is None and self.texture is None:
            return np.repeat(self.color[None], len(triangle), axis=0)
        corners = self.vertices[self.faces[triangle]]
        scale = float(np.max(np.ptp(self.vertices, axis=0))) or 1.0
        bary = trimesh.triangles.points_to_barycentric(corners / scale, points / scale)
        if self.point_colors is not None:
            return np.einsum("ij,ijk->ik", bary, self.point_colors[self.faces[triangle]])
        uv = np.einsum("ij,ijk->ik", bary, self.tcoords[self.faces[triangle]])
        sample = sample_bilinear if self.interpolate_texture else sample_nearest
        return sample(self.texture, uv) * self.color


def sample_nearest(image: ArrayLike, uv: ArrayLike) -> np.ndarray:
    """Nearest-texel lookup with clamped edges (row 0 is ``v = 0``)."""
    h, w = image.shape[:2]
    x = np.clip(np.floor(uv[:, 0] * w).astype(int), 0, w - 1)
    y = np.clip(np.floor(uv[:, 1] * h).astype(int), 0, h - 1)
    return image[y, x]


def sample_bilinear(image: ArrayLike, uv: ArrayLike) -> np.ndarray:
    """Bilinear lookup with clamped edges.

    Parameters
    ----------
    image : (h, w, c) float
        Row 0 is ``v = 0``.
    uv : (n, 2) float

    Returns
    -------
    (n, c) float
    """
    h, w = image.shape[:2]
    x = np.clip(uv[:, 0] * w - 0.5, 0, w - 1)
    y = np.clip(uv[:, 1] * h - 0.5, 0, h - 1)
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    x1, y1 = np.minimum(x0 + 1, w - 1), np.minimum(y0 + 1, h - 1)
    fx, fy = (x - x0)[:, None], (y - y0)[:, None]
    top = image[y0, x0] * (1 - fx) + image[y0, x1] * fx
    bottom = image[y1, x0] * (1 - fx) + image[y1, x1] * fx
    return top * (1 - fy) + bottom * fy


class Scene:
    """Meshes traced together, with a cached intersector per hidden set.

    Parameters
    ----------
    meshes : list of SceneMesh
    background : (3,) float
    """

    def __init__(self, meshes: list[SceneMesh], background=(0.0, 0.0, 0.0)) -> None:
        if not meshes:
            raise ValueError("a reference scene needs at least one mesh")
        self.meshes = meshes
        self.background = np.asarray(background, dtype=float)
        self._cache: dict[frozenset, tuple] = {}

    @property
    def scale(self) -> float:
        """Diagonal of all meshes' bounds."""
        v = np.concatenate([m.vertices for m in self.meshes])
        return float(np.linalg.norm(v.max(axis=0) - v.min(axis=0)))

    def _combined(self, hidden: frozenset):
        if hidden not in self._cache:
            keep = [i for i in range(len(self.meshes)) if i not in hidden]
            offsets = np.cumsum([0] + [len(self.meshes[i].vertices) for i in keep])
            vertices = np.concatenate([self.meshes[i].vertices for i in keep])
            faces = np.concatenate(
                [self.meshes[i].faces + o for i, o in zip(keep, offsets, strict=False)]
            )
            normals = np.concatenate([self.meshes[i].normals for i in keep])
            owner = np.concatenate([np.full(len(self.meshes[i].faces), i) for i in keep])
            first_face = np.concatenate([[0], np.cumsum([len(self.meshes[i].faces) for i in keep])])
            local = np.concatenate([np.arange(len(self.meshes[i].faces)) for i in keep])
            self._cache[hidden] = (
                ray_mesh.make_mesh(vertices, faces),
                normals,
                owner,
                local,
                first_face,
            )
        return self._cache[hidden]

    def cast(self, origins, directions, hidden=frozenset()):
        """First hits, with the mesh index and local triangle of each."""
        mesh, normals, owner, local, _ = self._combined(frozenset(hidden))
        hits = ray_mesh.first_hits(mesh, origins, directions, normals)
        which = np.where(hits.hit, owner[np.maximum(hits.triangle, 0)], -1)
        tri = np.where(hits.hit, local[np.maximum(hits.triangle, 0)], -1)
        return hits, which, tri


@dataclass
class Truth:
    """A traced image and what each pixel saw.

    Attributes
    ----------
    image : (h, w, 3) float
    reflector : (h, w) bool
        The primary ray hit a reflector.
    mesh_index : (h, w) int
        Mesh the primary ray hit (-1: background).
    reflection_eye : (h, w, 3) float
        Eye-space mirror direction at reflector pixels (NaN elsewhere).
    """

    image: np.ndarray
    reflector: np.ndarray
    mesh_index: np.ndarray
    reflection_eye: np.ndarray


def _shade(
    scene: Scene,
    origins: ArrayLike,
    directions: ArrayLike,
    mode: str,
    depth: int,
    hidden: frozenset,
    glossy_rays: bool = True,
):
    hits, which, tri = scene.cast(origins, directions, hidden)
    colors = np.repeat(scene.background[None], len(origins), axis=0)
    for index in np.unique(which[which >= 0]):
        mesh = scene.meshes[index]
        sel = which == index
        if not mesh.reflector:
            colors[sel] = mesh.colors_at(tri[sel], hits.points[sel])
            continue
        if depth <= 0:
            colors[sel] = 0.0  # out of bounces: black, as a real mirror chain fades
            continue
        if mode == "surface":
            start = hits.points[sel] + hits.normals[sel] * (1e-6 * scene.scale)
            again = frozenset()
        else:
            start = np.repeat(mesh.centroid[None], sel.sum(), axis=0)
            again = frozenset({int(index)})
        if mesh.f0 is not None and mesh.roughness > 0.0 and glossy_rays:
            # Glossy: many rays per pixel; the bounces after them are mirror rays (a
            # tree of glossy rays would cost the count to the power of the bounces).
            count = glossy.SAMPLES
            rays, weights, v_dot_h = glossy.sample_rays(
                directions[sel], hits.normals[sel], mesh.roughness, count
            )
            seen = _shade(
                scene, np.repeat(start, count, axis=0), rays, mode, depth - 1, again, False
            )
            colors[sel] = glossy.combine(seen, weights, v_dot_h, mesh.f0, count)
            continue
        r = spheremap.reflect(directions[sel], hits.normals[sel])
        seen = _shade(scene, start, r, mode, depth - 1, again, glossy_rays)
        if mesh.f0 is not None:  # a smooth PBR surface: its Fresnel weight, no blur
            n_dot_v = np.clip(-np.sum(directions[sel] * hits.normals[sel], axis=1), 0.0, 1.0)
            seen = glossy.combine(seen, np.ones(len(seen)), n_dot_v, mesh.f0, 1)
        colors[sel] = seen
    return colors


def render_truth(
    scene: Scene,
    composite: ArrayLike,
    view: ArrayLike,
    width: int,
    height: int,
    *,
    mode: str = "surface",
    bounces: int = 4,
) -> Truth:
    """Trace the scene from a camera.

    Parameters
    ----------
    scene : Scene
    composite, view : (4, 4) float
        Camera matrices (:func:`pvenvmap.render.actor_data.camera_matrices`).
    width, height : int
    mode : {"surface", "centroid"}
    bounces : int, default: 4
        Mirror bounces followed before giving up (black).

    Returns
    -------
    Truth
    """
    if mode not in ("surface", "centroid"):
        raise ValueError(f"mode must be 'surface' or 'centroid', got {mode!r}")
    origins, directions = camera_rays.camera_rays(composite, width, height)
    hits, which, _ = scene.cast(origins, directions)
    image = _shade(scene, origins, directions, mode, bounces, frozenset())
    is_reflector = np.zeros(len(origins), dtype=bool)
    for i, mesh in enumerate(scene.meshes):
        if mesh.reflector:
            is_reflector |= which == i
    reflection = np.full((len(origins), 3), np.nan)
    if is_reflector.any():
        r = spheremap.reflect(directions[is_reflector], hits.normals[is_reflector])
        reflection[is_reflector] = r @ np.asarray(view, float)[:3, :3].T
    return Truth(
        image.reshape(height, width, 3),
        is_reflector.reshape(height, width),
        which.reshape(height, width),
        reflection.reshape(height, width, 3),
    )


# -- from a plotter (the only VTK-facing part) ----------------------------------------


def _actor_mesh(actor: vtkActor, reflector: bool) -> SceneMesh:
    from ..render.actor_data import CELL_IDS, POINT_IDS, world_surface

    surface = world_surface(actor)
    mapper = actor.GetMapper()
    prop = actor.GetProperty()
    mesh = SceneMesh(
        vertices=np.asarray(surface.points, dtype=float),
        faces=np.asarray(surface.regular_faces, dtype=np.int64),
        normals=np.asarray(surface.point_data["Normals"], dtype=float),
        color=np.array(prop.GetColor(), dtype=float),
        reflector=reflector,
    )
    if reflector and prop.GetInterpolation() == 3:  # VTK_PBR: the material shapes it
        mesh.roughness = float(prop.GetRoughness())
        # VTK's PBR takes a property's colour as linear
        mesh.f0 = ggx.base_f0(np.asarray(prop.GetColor(), float), prop.GetMetallic())
    if mapper.GetScalarVisibility():
        colors = mapper.MapScalars(1.0)
        coordinates = mapper.GetColorCoordinates()
        original = mapper.GetInput()
        if coordinates is not None and mapper.GetColorTextureMap() is not None:
            # Interpolate-before-map: VTK interpolates a coordinate into a
            # colour texture per fragment; so does the truth.
            coords = (
                vtk_to_numpy(coordinates).astype(float).reshape(original.GetNumberOfPoints(), -1)
            )
            if coords.shape[1] == 1:
                coords = np.column_stack([coords[:, 0], np.full(len(coords), 0.5)])
            texture_map = mapper.GetColorTextureMap()
            dims = texture_map.GetDimensions()
            data = vtk_to_numpy(texture_map.GetPointData().GetScalars()).astype(float) / 255.0
            mesh.texture = data.reshape(dims[1], dims[0], -1)[:, :, :3]
            mesh.tcoords = coords[np.asarray(surface.point_data[POINT_IDS])]
            mesh.color = np.ones(3)
            mesh.interpolate_texture = False  # VTK's colour texture is not interpolated
            return mesh
        if colors is not None and colors.GetNumberOfTuples():
            rgb = vtk_to_numpy(colors)[:, :3].astype(float) / 255.0
            # Colours were mapped on the mapper's input: index them through
            # the ids world_surface carried across triangulation.
            if len(rgb) == original.GetNumberOfPoints():
                mesh.point_colors = rgb[np.asarray(surface.point_data[POINT_IDS])]
            elif len(rgb) == original.GetNumberOfCells():
                mesh.face_colors = rgb[np.asarray(surface.cell_data[CELL_IDS])]
    texture = actor.GetTexture()
    if texture is not None and surface.active_texture_coordinates is not None:
        image = texture.GetInput()
        dims = image.GetDimensions()
        data = vtk_to_numpy(image.GetPointData().GetScalars()).astype(float) / 255.0
        mesh.texture = data.reshape(dims[1], dims[0], -1)[:, :, :3]
        mesh.tcoords = np.asarray(surface.active_texture_coordinates, dtype=float)
        mesh.interpolate_texture = bool(texture.GetInterpolate())
    return mesh


def scene_from_plotter(plotter: pv.Plotter, *, renderer: vtkRenderer | None = None) -> Scene:
    """Build a :class:`Scene` from a plotter's visible actors.

    Reflectors are the actors that have a dynamic reflection.
    """
    from ..render.cube_capture import scene_props

    renderer = plotter.renderer if renderer is None else renderer
    reflections = getattr(plotter, "reflections", None)
    reflector_ids = {id(r.actor) for r in reflections} if reflections is not None else set()
    meshes = []
    for prop in scene_props(renderer):
        if prop.IsA("vtkActor") and prop.GetMapper() is not None:
            meshes.append(_actor_mesh(prop, id(prop) in reflector_ids))
    return Scene(meshes, background=renderer.GetBackground())

"""Ray-mesh intersection with interpolated normals (numpy + trimesh).

Embree (``embreex``, a dependency of pvenvmap on x86-64) is used through
trimesh where it is installed; trimesh's own, about 15x slower, otherwise.
Both give the first hit.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np
import trimesh

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


try:  # pragma: no cover - depends on the optional extra
    import embreex  # noqa: F401

    _HAVE_EMBREE = True
except ImportError:  # pragma: no cover
    _HAVE_EMBREE = False


class Hits(NamedTuple):
    """First hits of a batch of rays.

    Attributes
    ----------
    hit : (n,) bool
    triangle : (n,) int
        Index of the triangle hit (-1 where missed).
    points : (n, 3) float
        Hit points (NaN where missed).
    normals : (n, 3) float
        Interpolated unit normals, facing the incoming ray (NaN where missed).
    distance : (n,) float
        ``inf`` where missed.
    """

    hit: np.ndarray
    triangle: np.ndarray
    points: np.ndarray
    normals: np.ndarray
    distance: np.ndarray


def make_mesh(vertices: ArrayLike, faces: ArrayLike) -> trimesh.Trimesh:
    """A trimesh for ray casting (no processing, so indices stay as given).

    The mesh is stored centred and scaled to unit size: Embree works in
    float32 with fixed tolerances, and misses every hit on a scene 1e-6
    units across.  :func:`first_hits` maps rays in and points out.
    """
    vertices = np.asarray(vertices, float)
    center = 0.5 * (vertices.min(axis=0) + vertices.max(axis=0)) if len(vertices) else np.zeros(3)
    size = float(np.max(vertices.max(axis=0) - vertices.min(axis=0))) if len(vertices) else 1.0
    size = size if size > 0 else 1.0
    mesh = trimesh.Trimesh((vertices - center) / size, np.asarray(faces, np.int64), process=False)
    mesh.metadata["pvenvmap_center"] = center
    mesh.metadata["pvenvmap_size"] = size
    return mesh


def first_hits(
    mesh: trimesh.Trimesh,
    origins: ArrayLike,
    directions: ArrayLike,
    vertex_normals: ArrayLike | None = None,
) -> Hits:
    """Cast rays at a triangle mesh.

    Parameters
    ----------
    mesh : trimesh.Trimesh
    origins, directions : (n, 3) float
    vertex_normals : (v, 3) float, optional
        Normals to interpolate; defaults to the face normals (flat).

    Returns
    -------
    Hits
    """
    center = mesh.metadata.get("pvenvmap_center", np.zeros(3))
    size = mesh.metadata.get("pvenvmap_size", 1.0)
    origins = np.asarray(origins, dtype=float)
    directions = np.asarray(directions, dtype=float)
    n = len(origins)
    triangle = np.full(n, -1, dtype=np.int64)
    points = np.full((n, 3), np.nan)
    if n and len(mesh.faces):
        # trimesh's own intersector (no Embree) pairs every ray with every
        # triangle whose box its box touches (all of them, for rays inside a
        # room): about 2 million pairs a batch keeps that to a few hundred MB.
        batch = n if _HAVE_EMBREE else max(16, 2_000_000 // len(mesh.faces))
        scaled = (origins - center) / size
        for start in range(0, n, batch):
            stop = min(start + batch, n)
            locations, ray_index, tri_index = mesh.ray.intersects_location(
                scaled[start:stop], directions[start:stop], multiple_hits=False
            )
            triangle[ray_index + start] = tri_index
            points[ray_index + start] = locations * size + center
    hit = triangle >= 0
    distance = np.full(n, np.inf)
    distance[hit] = np.linalg.norm(points[hit] - origins[hit], axis=1)
    normals = np.full((n, 3), np.nan)
    if hit.any():
        tri = triangle[hit]
        if vertex_normals is None:
            nrm = mesh.face_normals[tri]
        else:
            corners = mesh.vertices[mesh.faces[tri]]
            bary = trimesh.triangles.points_to_barycentric(corners, (points[hit] - center) / size)
            vn = np.asarray(vertex_normals, dtype=float)[mesh.faces[tri]]
            nrm = np.einsum("ij,ijk->ik", bary, vn)
        nrm = nrm / np.linalg.norm(nrm, axis=1, keepdims=True)
        # Face the normal against the ray, as two-sided lighting does.
        flip = np.sum(nrm * directions[hit], axis=1) > 0
        nrm[flip] *= -1.0
        normals[hit] = nrm
    return Hits(hit, triangle, points, normals, distance)

"""The shape checks' pure parts: closure and flatness, against slower references."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import ConvexHull

from pvenvmap.geometry import mirror, shape


def _edge_counts(triangles: np.ndarray) -> np.ndarray:
    """How many triangles share each edge: the slow, obvious reference."""
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    _, counts = np.unique(np.sort(edges, axis=1), axis=0, return_counts=True)
    return counts


@settings(max_examples=60, deadline=None)
@given(
    st.integers(8, 200),
    st.integers(0, 2**32 - 1),
    st.integers(0, 5),
    st.booleans(),
)
def test_a_mesh_is_closed_exactly_when_every_edge_has_two_triangles(n, seed, removed, duplicate):
    points = np.random.default_rng(seed).normal(size=(n, 3))
    triangles = ConvexHull(points).simplices  # a closed surface
    rng = np.random.default_rng(seed + 1)
    if removed:
        triangles = np.delete(triangles, rng.choice(len(triangles), removed, replace=False), 0)
    if duplicate:  # a third triangle on some edge: non-manifold, as vtkFeatureEdges counts it
        triangles = np.vstack([triangles, triangles[:1]])
        triangles[-1, 2] = n + 1 if triangles[-1, 2] != n + 1 else n + 2
    expected = bool(np.all(_edge_counts(triangles) == 2))
    assert shape.is_closed(triangles) == expected
    assert shape.is_closed(triangles[:, ::-1]) == expected  # winding does not matter


@settings(max_examples=60, deadline=None)
@given(st.integers(3, 500), st.integers(0, 2**32 - 1), st.floats(0.0, 0.2))
def test_the_plane_fit_agrees_with_the_svd(n, seed, bump):
    rng = np.random.default_rng(seed)
    points = rng.uniform(-1, 1, size=(n, 3)) * [3.0, 2.0, bump] + [10.0, -5.0, 2.0]
    try:
        center, normal, deviation = mirror.fit_plane(points)
    except ValueError:
        return  # too few independent points
    centred = points - points.mean(axis=0)
    reference = np.linalg.svd(centred, full_matrices=False)[2][-1]
    extent = np.linalg.norm(points.max(axis=0) - points.min(axis=0))
    assert np.allclose(center, points.mean(axis=0))
    assert abs(abs(normal @ reference) - 1.0) < 1e-6
    assert abs(deviation - np.max(np.abs(centred @ reference)) / extent) < 1e-6


def test_a_quad_mesh_is_closed_as_its_triangles_are():
    """The shape check keeps a structured surface's quads: their edges count as the
    triangles' outer edges do."""
    import pyvista as pv

    cube = pv.Cube()  # six quads
    quads = cube.regular_faces
    assert quads.shape == (6, 4)
    assert shape.is_closed(quads) and shape.is_closed(cube.triangulate().regular_faces)
    assert not shape.is_closed(quads[:5])
    assert not shape.is_closed(cube.triangulate().regular_faces[:11])
    grid = pv.Plane(i_resolution=5, j_resolution=4)  # open
    assert not shape.is_closed(grid.regular_faces)


@settings(max_examples=60, deadline=None)
@given(st.integers(8, 300), st.integers(0, 2**32 - 1))
def test_a_convex_hull_is_seen_convex(n, seed):
    """Vertex normals averaged from the facets round a vertex make supporting planes."""
    points = np.random.default_rng(seed).normal(size=(n, 3)) * [3.0, 1.0, 0.5]
    hull = ConvexHull(points)
    normals = np.zeros_like(points)
    for simplex, equation in zip(hull.simplices, hull.equations, strict=True):
        normals[simplex] += equation[:3]
    used = np.unique(hull.simplices)
    assert shape.seen_convex(points[used], normals[used])


def test_a_dent_or_a_fold_is_not_seen_convex():
    import pyvista as pv

    sphere = pv.Sphere(theta_resolution=60, phi_resolution=60)
    dented = sphere.points.copy()
    cap = dented[:, 2] > 0.4  # a cap pressed in
    dented[cap, 2] = 0.8 - dented[cap, 2]
    torus = pv.ParametricTorus().compute_normals()
    assert shape.seen_convex(sphere.points, sphere.point_data["Normals"])
    assert not shape.seen_convex(dented, sphere.point_data["Normals"])
    assert not shape.seen_convex(torus.points, torus.point_data["Normals"])


@settings(max_examples=60, deadline=None)
@given(st.integers(8, 200), st.integers(0, 2**32 - 1), st.integers(0, 3))
def test_a_hull_wound_outwards_is_closed_and_oriented_until_a_face_turns(n, seed, turned):
    points = np.random.default_rng(seed).normal(size=(n, 3))
    hull = ConvexHull(points)
    triangles = hull.simplices.copy()
    # scipy leaves the winding arbitrary: wind each face so its normal points outwards
    corners = points[triangles]
    normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    inward = np.einsum("ij,ij->i", normal, corners[:, 0] - points[hull.vertices].mean(0)) < 0
    triangles[inward] = triangles[inward, ::-1]
    assert shape.is_closed_and_oriented(triangles, n)
    assert shape.is_closed_and_oriented(triangles[:, ::-1], n)  # wound inwards: still consistent
    centre = points[hull.vertices].mean(0)
    assert shape.winding_sign(points[triangles], centre) == 1
    assert shape.winding_sign(points[triangles[:, ::-1]], centre) == -1
    if turned:
        rng = np.random.default_rng(seed + 1)
        flip = rng.choice(len(triangles), turned, replace=False)
        triangles[flip] = triangles[flip, ::-1]
        assert not shape.is_closed_and_oriented(triangles, n)
        assert shape.winding_sign(points[triangles], centre) == 0
    assert not shape.is_closed_and_oriented(triangles[1:], n)  # a hole


def test_a_quad_mesh_is_oriented_as_pyvista_winds_it():
    import pyvista as pv

    cube = pv.Cube()  # six quads on eight points
    assert shape.is_closed_and_oriented(cube.regular_faces, cube.n_points)
    assert shape.winding_sign(cube.points[cube.regular_faces[:, :3]], cube.center) == 1
    sphere = pv.Sphere()
    corners = sphere.points[sphere.regular_faces]
    assert shape.is_closed_and_oriented(sphere.regular_faces, sphere.n_points)
    assert shape.winding_sign(corners, sphere.center) == 1  # outwards, as VTK draws front faces


def _outward_hull(n, seed):
    points = np.random.default_rng(seed).normal(size=(n, 3))
    hull = ConvexHull(points)
    triangles = hull.simplices.copy()
    corners = points[triangles]
    normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    inside = points[hull.vertices].mean(0)
    inward = np.einsum("ij,ij->i", normal, corners[:, 0] - inside) < 0
    triangles[inward] = triangles[inward, ::-1]
    return points, triangles, hull


@settings(max_examples=40, deadline=None)
@given(st.integers(8, 200), st.integers(0, 2**32 - 1), st.floats(-1.0, 1.0))
def test_the_signed_volume_is_the_hulls_and_its_sign_the_winding(n, seed, shift):
    points, triangles, hull = _outward_hull(n, seed)
    points = points + shift * 10.0  # the volume does not depend on where the origin is
    np.testing.assert_allclose(shape.signed_volume(points, triangles), hull.volume, rtol=1e-9)
    np.testing.assert_allclose(shape.signed_volume(points, triangles[:, ::-1]), -hull.volume)


@settings(max_examples=40, deadline=None)
@given(st.integers(8, 200), st.integers(0, 2**32 - 1), st.booleans(), st.floats(0.0, 0.05))
def test_a_winding_sample_follows_a_surface_turned_inside_out(n, seed, convex, wobble):
    points, triangles, _ = _outward_hull(n, seed)
    sample = shape.WindingSample(points, triangles, convex=convex)
    assert sample.winding == 1
    rng = np.random.default_rng(seed + 2)
    rotation, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    rotation *= np.sign(np.linalg.det(rotation))  # a proper rotation
    moved = points @ rotation.T * 2.0 + 5.0 + wobble * rng.normal(size=points.shape)

    def outward(p):
        return sample.outward(p[sample.ids], 0.5 * (p.min(axis=0) + p.max(axis=0)))

    assert outward(moved) in (1, 0)  # a wobble may leave it unsure, never wrong
    assert outward(points) == 1
    assert outward(-points) == -1  # mirrored through a point
    assert outward(points * np.array([-1.0, 1.0, 1.0])) == -1  # mirrored in a plane
    inwards = shape.WindingSample(points, triangles[:, ::-1], convex=convex)
    assert inwards.winding == -1


@settings(max_examples=60, deadline=None)
@given(
    count=st.integers(8, 1000),
    axis=st.tuples(*[st.floats(-1.0, 1.0) for _ in range(3)]).filter(
        lambda a: np.linalg.norm(a) > 0.1
    ),
)
def test_sphere_directions_are_unit_and_fill_every_hemisphere_evenly(count, axis):
    directions = shape.sphere_directions(count)
    assert directions.shape == (count, 3)
    np.testing.assert_allclose(np.linalg.norm(directions, axis=1), 1.0, atol=1e-12)
    axis = np.asarray(axis) / np.linalg.norm(axis)
    # a hemisphere holds half of them, within what one direction's boundary can tip
    assert abs((directions @ axis > 0).mean() - 0.5) <= 1.0 / np.sqrt(count)

"""Sphere-map coordinates and the disc mesh."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pvenvmap.geometry import cube, sizing, spheremap

directions = st.lists(st.floats(-1, 1), min_size=3, max_size=3).filter(
    lambda v: np.linalg.norm(v) > 1e-3
)
# At the singular rim (straight away from the viewer) both formulas lose all
# digits to cancellation; the identities are checked everywhere else.
off_rim_directions = directions.filter(lambda v: v[2] / np.linalg.norm(v) >= -1 + 1e-6)


def gl_sphere_map(r):
    """The GL_SPHERE_MAP formula, written out as the spec gives it."""
    r = r / np.linalg.norm(r)
    m = 2.0 * np.sqrt(r[0] ** 2 + r[1] ** 2 + (r[2] + 1.0) ** 2)
    return np.array([r[0] / m + 0.5, r[1] / m + 0.5])


@settings(max_examples=200, deadline=None)
@given(off_rim_directions)
def test_spheremap_matches_gl_formula_and_half_angle_radius(d):
    d = np.asarray(d, float)
    unit = d / np.linalg.norm(d)
    st_ = spheremap.direction_to_spheremap(d[None])[0]
    assert np.allclose(st_, gl_sphere_map(d), atol=1e-12)
    theta = np.arctan2(np.linalg.norm(unit[:2]), unit[2])
    assert np.isclose(2 * np.linalg.norm(st_ - 0.5), np.sin(theta / 2), atol=1e-12)


@settings(max_examples=200, deadline=None)
@given(off_rim_directions)
def test_spheremap_round_trip(d):
    d = np.asarray(d, float)
    unit = d / np.linalg.norm(d)
    back = spheremap.spheremap_to_direction(spheremap.direction_to_spheremap(d[None]))[0]
    assert np.allclose(back, unit, atol=1e-6)


def test_reflect_about_normal():
    r = spheremap.reflect([[0, 0, -1]], [[0, 0, 1]])
    assert np.allclose(r, [[0, 0, 1]])
    r = spheremap.reflect([[1, 0, -1]], [[0, 0, 1]])
    assert np.allclose(r, [[1 / np.sqrt(2), 0, 1 / np.sqrt(2)]])


@pytest.mark.parametrize("subdivisions", [1, 4, 16])
def test_every_vertex_sits_where_its_direction_maps(subdivisions):
    scale = cube.fov_scale(128)
    mesh = spheremap.disc_mesh(subdivisions=subdivisions, scale=scale)
    xy = mesh.points[:, :2]
    rho = np.linalg.norm(xy, axis=1)
    regular = (mesh.directions[:, 2] > -1 + 1e-9) & (rho <= 1 + 1e-12)
    assert np.allclose(
        0.5 + 0.5 * xy[regular], spheremap.direction_to_spheremap(mesh.directions[regular])
    )
    # texture coordinates point at each vertex's direction in the atlas
    assert np.allclose(cube.atlas_to_direction(mesh.tcoords, scale), mesh.directions, atol=1e-9)
    # the singular direction unwraps onto the rim (and the skirt beyond it)
    singular = mesh.directions[:, 2] < -1 + 1e-9
    assert np.all(rho[singular] >= 1 - 1e-12)


@pytest.mark.parametrize("subdivisions", [2, 8, 24])
def test_disc_mesh_covers_the_disc_without_folds(subdivisions):
    mesh = spheremap.disc_mesh(subdivisions=subdivisions)
    areas = spheremap.signed_areas(mesh.points[:, :2], mesh.triangles)
    assert np.all(areas > 0)
    radii = np.linalg.norm(mesh.points[mesh.triangles][:, :, :2], axis=2)
    inside = np.all(radii <= 1 + 1e-9, axis=1)  # the skirt lies outside
    # an inscribed polygonal disc: total area below pi, converging to it
    assert np.pi * (1 - 2.0 / subdivisions**2) < areas[inside].sum() <= np.pi


def test_no_triangle_cuts_across_the_disc():
    mesh = spheremap.disc_mesh(subdivisions=16)
    corners = mesh.points[mesh.triangles][:, :, :2]
    longest = np.max(np.linalg.norm(corners - np.roll(corners, 1, axis=1), axis=2), axis=1)
    assert longest.max() < 0.2


def interpolated_lookup_error(subdivisions, dirs, scale):
    """Angle (degrees) between each direction and what the disc mesh samples for it."""
    mesh = spheremap.disc_mesh(subdivisions=subdivisions, scale=scale)
    tri = mesh.points[mesh.triangles][:, :, :2]
    v0, v1, v2 = tri[:, 0], tri[:, 1], tri[:, 2]
    denom = (v1[:, 1] - v2[:, 1]) * (v0[:, 0] - v2[:, 0]) + (v2[:, 0] - v1[:, 0]) * (
        v0[:, 1] - v2[:, 1]
    )
    out = np.full(len(dirs), np.nan)
    for i, p in enumerate(spheremap.direction_to_disc(dirs)):
        a = (v1[:, 1] - v2[:, 1]) * (p[0] - v2[:, 0]) + (v2[:, 0] - v1[:, 0]) * (p[1] - v2[:, 1])
        b = (v2[:, 1] - v0[:, 1]) * (p[0] - v2[:, 0]) + (v0[:, 0] - v2[:, 0]) * (p[1] - v2[:, 1])
        a, b = a / denom, b / denom
        c = 1 - a - b
        k = np.flatnonzero((a >= -1e-9) & (b >= -1e-9) & (c >= -1e-9))
        assert len(k), "a direction fell outside every disc triangle"
        t = mesh.triangles[k[0]]
        uv = (
            a[k[0]] * mesh.tcoords[t[0]]
            + b[k[0]] * mesh.tcoords[t[1]]
            + c[k[0]] * mesh.tcoords[t[2]]
        )
        looked_up = cube.atlas_to_direction(uv[None], scale)[0]
        out[i] = np.degrees(np.arccos(np.clip(looked_up @ dirs[i], -1, 1)))
    return out


def test_mesh_interpolation_error_shrinks_with_detail():
    """Linear interpolation over disc triangles samples close to the exact direction.

    Measured (points spread over every triangle, 256-px faces): subdivisions 16
    gives at most 0.88 degrees below 150 degrees from the view axis, 32 gives 0.23.
    """
    rng = np.random.default_rng(0)
    dirs = rng.normal(size=(600, 3))
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    theta = spheremap.reflection_angle_degrees(dirs)
    scale = cube.fov_scale(256)
    below = theta < 150
    coarse = interpolated_lookup_error(16, dirs, scale)
    fine = interpolated_lookup_error(32, dirs, scale)
    assert coarse[below].max() < 1.0
    assert fine[below].max() < 0.3
    # second-order convergence: doubling the detail cuts the error ~4x
    assert np.median(fine) < 0.4 * np.median(coarse)


def test_bad_arguments_raise():
    with pytest.raises(ValueError, match="subdivisions"):
        spheremap.disc_mesh(subdivisions=0)
    with pytest.raises(ValueError, match="scale"):
        spheremap.disc_mesh(scale=0.5)
    with pytest.raises(ValueError, match="outside the disc"):
        spheremap.spheremap_to_direction([[1.0, 1.0]])


def sampled_lookup_error(mesh, scale):
    """(angle from the view axis, lookup error) in degrees at points spread over every triangle."""
    weights = (
        np.array([[a, b, 6 - a - b] for a in range(7) for b in range(7 - a)], dtype=float) / 6.0
    )
    xy = np.einsum("sk,tkd->tsd", weights, mesh.points[mesh.triangles][:, :, :2]).reshape(-1, 2)
    uv = np.einsum("sk,tkd->tsd", weights, mesh.tcoords[mesh.triangles]).reshape(-1, 2)
    inside = np.linalg.norm(xy, axis=1) < 1.0 - 1e-9
    exact = spheremap.spheremap_to_direction(0.5 * xy[inside] + 0.5)
    looked_up = cube.atlas_to_direction(uv[inside], scale)
    error = np.degrees(np.arccos(np.clip(np.sum(exact * looked_up, axis=1), -1.0, 1.0)))
    return spheremap.reflection_angle_degrees(exact), error


@pytest.mark.parametrize("face_size", [32, 64, 128, 256, 512])
def test_auto_subdivisions_keep_the_mesh_error_under_half_a_face_texel(face_size):
    scale = cube.fov_scale(face_size)
    half_texel = np.degrees(1.0 / face_size)
    n = sizing.auto_subdivisions(face_size)
    theta, error = sampled_lookup_error(spheremap.disc_mesh(subdivisions=n, scale=scale), scale)
    assert error[theta < 150].max() <= half_texel
    # and it is the coarse end of what does: a fifth fewer quads would not
    coarser = spheremap.disc_mesh(subdivisions=int(0.8 * n), scale=scale)
    theta, error = sampled_lookup_error(coarser, scale)
    assert error[theta < 150].max() > half_texel


def test_back_face_rings_beyond_the_default_add_nothing():
    scale = cube.fov_scale(256)
    default = spheremap.disc_mesh(subdivisions=24, scale=scale)
    doubled = spheremap.disc_mesh(subdivisions=24, scale=scale, rings=48)
    theta, error = sampled_lookup_error(default, scale)
    theta2, error2 = sampled_lookup_error(doubled, scale)
    assert len(doubled.triangles) > 1.3 * len(default.triangles)
    assert error[theta < 170].max() < error2[theta2 < 170].max() + 0.05


@pytest.mark.parametrize(("face_size", "map_size"), [(256, 256), (512, 256), (128, 64)])
def test_auto_subdivisions_follow_a_coarser_sphere_map(face_size, map_size):
    scale = cube.fov_scale(face_size)
    # half a texel of whichever is coarser: face (2 / face rad) or map (4 / map rad)
    half_texel = np.degrees(max(1.0 / face_size, 2.0 / map_size))
    n = sizing.auto_subdivisions(face_size, map_size)
    assert n < sizing.auto_subdivisions(face_size)
    theta, error = sampled_lookup_error(spheremap.disc_mesh(subdivisions=n, scale=scale), scale)
    assert error[theta < 150].max() <= half_texel

"""A flat mirror's geometry: identities that must hold exactly."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from pvenvmap.geometry import mirror

unit = st.tuples(*[st.floats(-1, 1)] * 3).filter(lambda v: np.linalg.norm(v) > 0.1)
point = st.tuples(*[st.floats(-100, 100)] * 3)


def perspective(angle=30.0, aspect=1.5, near=0.1, far=100.0):
    f = 1.0 / np.tan(np.radians(angle) / 2)
    return np.array(
        [
            [f / aspect, 0, 0, 0],
            [0, f, 0, 0],
            [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)],
            [0, 0, -1, 0],
        ]
    )


@given(point, unit, point)
def test_reflection_is_an_involution_that_fixes_the_plane(center, normal, x):
    R = mirror.reflection_matrix(center, normal)
    assert np.allclose(R @ R, np.eye(4), atol=1e-9)
    assert np.isclose(np.linalg.det(R), -1.0)
    n = np.asarray(normal) / np.linalg.norm(normal)
    on_plane = np.asarray(x) - ((np.asarray(x) - center) @ n) * n
    assert np.allclose(R @ np.r_[on_plane, 1], np.r_[on_plane, 1], atol=1e-7)
    mirrored = (R @ np.r_[x, 1])[:3]
    assert np.isclose((mirrored - center) @ n, -((np.asarray(x) - center) @ n), atol=1e-7)


@given(st.floats(-0.9, 0.5), st.floats(0.05, 0.4), st.floats(-0.9, 0.5), st.floats(0.05, 0.4))
def test_crop_maps_its_rectangle_onto_the_whole_square(x0, w, y0, h):
    P = perspective()
    rect = (x0, x0 + w, y0, y0 + h)
    cropped = mirror.crop_projection(P, rect)
    for x, y in [(x0, y0), (x0 + w, y0 + h)]:
        # a point P puts at (x, y) lands on a corner of the cropped square
        eye = np.linalg.solve(P, [x, y, 0.3, 1.0])
        clip = cropped @ eye
        assert np.allclose(np.abs(clip[:2] / clip[3]), 1.0)
    assert np.allclose(cropped[2:], P[2:])


def orthographic(near=0.1, far=50.0, half=2.0):
    """glOrtho(-half, half, -half, half, near, far)."""
    return np.array(
        [
            [1 / half, 0, 0, 0],
            [0, 1 / half, 0, 0],
            [0, 0, -2 / (far - near), -(far + near) / (far - near)],
            [0, 0, 0, 1.0],
        ]
    )


@pytest.mark.parametrize("projection", [perspective, orthographic])
@given(normal=unit, distance=st.floats(-20.0, -0.5))
def test_oblique_near_plane_puts_the_plane_at_depth_minus_one(projection, normal, distance):
    """For perspective and parallel (orthographic) projections alike."""
    n = np.asarray(normal) / np.linalg.norm(normal)
    if n[2] > -0.2:  # a plane the eye looks at, in front of it
        n = np.array([n[0], n[1], -abs(n[2]) - 0.2])
        n /= np.linalg.norm(n)
    # points p with n . p = -distance * ... : the plane n.p + d = 0 with the eye on the
    # negative side (d < 0) means kept points are beyond the plane
    d = distance * 0.5  # < 0
    P = projection()
    oblique = mirror.oblique_near_plane(P, np.r_[n, d])
    assert np.allclose(oblique[[0, 1, 3]], P[[0, 1, 3]])
    # a point on the plane, in view: NDC depth -1
    on_plane = -d * n / (n @ n)
    clip = oblique @ np.r_[on_plane, 1.0]
    assert clip[3] > 0 and np.isclose(clip[2] / clip[3], -1.0, atol=1e-6)
    # beyond the plane (kept): depth above -1; before it: clipped (below -1)
    beyond = on_plane + 0.1 * n
    before = on_plane - 0.1 * n
    z = [(oblique @ np.r_[p, 1.0]) for p in (beyond, before)]
    assert z[0][2] / z[0][3] > -1.0 > z[1][2] / z[1][3]


def test_oblique_near_plane_refuses_an_eye_on_the_kept_side():
    with pytest.raises(ValueError, match="eye"):
        mirror.oblique_near_plane(perspective(), [0, 0, -1, 2.0])


def test_fit_plane_finds_flat_and_bent_sets():
    rng = np.random.default_rng(0)
    rotation = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    flat = np.c_[rng.uniform(-1, 1, (50, 2)), np.zeros(50)] @ rotation
    _, normal, deviation = mirror.fit_plane(flat + 7.0)
    assert deviation < 1e-12
    bent = flat.copy()
    bent[0] += 0.05 * normal
    assert mirror.fit_plane(bent)[2] > 0.01
    with pytest.raises(ValueError, match="collinear"):
        mirror.fit_plane([[0, 0, 0], [1, 1, 1], [2, 2, 2]])


def test_footprint_bounds_the_points_and_knows_off_screen_and_behind():
    P = perspective()
    square = np.array([[-1, -1, -10], [1, -1, -10], [1, 1, -10], [-1, 1, -10]], float)
    x0, x1, y0, y1 = mirror.footprint(square, P)
    assert -1 < x0 < 0 < x1 < 1 and np.isclose(x0, -x1) and np.isclose(y0, -y1)
    assert mirror.footprint(square + np.array([100.0, 0, 0]), P) is None
    assert mirror.footprint(np.r_[square, [[0, 0, 5.0]]], P) == (-1.0, 1.0, -1.0, 1.0)

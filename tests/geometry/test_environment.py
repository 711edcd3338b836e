"""The environment's pure numpy functions: lat-long and cube-map lookups, the studio."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from pvenvmap.geometry import environment


def _rotation(angles):
    a, b, c = angles
    rx = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
    ry = np.array([[np.cos(b), 0, np.sin(b)], [0, 1, 0], [-np.sin(b), 0, np.cos(b)]])
    rz = np.array([[np.cos(c), -np.sin(c), 0], [np.sin(c), np.cos(c), 0], [0, 0, 1]])
    return rz @ ry @ rx


angles = st.tuples(*(st.floats(-np.pi, np.pi) for _ in range(3)))


@settings(max_examples=40, deadline=None)
@given(angles)
def test_each_lat_long_texel_centre_reads_back_its_own_texel(rotation_angles):
    """``sample_lat_long`` inverts ``lat_long_directions`` under any environment rotation:
    the skybox's texture and the lookup of an equirectangular image agree."""
    rotation = _rotation(rotation_angles)
    height, width = 16, 32
    directions = environment.lat_long_directions(width, height, rotation).reshape(-1, 3)
    index = np.arange(height * width, dtype=float)
    image = np.stack([index, index, index], axis=1).reshape(height, width, 3)
    got = environment.sample_lat_long(image, directions, rotation)[:, 0]
    np.testing.assert_array_equal(got, index)
    np.testing.assert_allclose(np.linalg.norm(directions, axis=1), 1.0)


@settings(max_examples=60, deadline=None)
@given(st.tuples(*(st.floats(-1, 1) for _ in range(3))).filter(lambda v: max(map(abs, v)) > 0.1))
def test_a_cube_map_looks_up_the_face_of_the_major_axis_at_any_length(vector):
    faces = [np.full((4, 4, 3), float(i)) for i in range(6)]
    d = np.asarray(vector)
    axis = int(np.argmax(np.abs(d)))
    if np.sort(np.abs(d))[-2] > np.abs(d[axis]) - 1e-9:
        return  # on an edge between faces: either is right
    expected = 2 * axis + (0 if d[axis] > 0 else 1)  # +x, -x, +y, -y, +z, -z
    for scale in (1.0, 7.5):
        assert environment.sample_cube_faces(faces, [d * scale])[0, 0] == expected


def test_a_cube_faces_texels_cover_it_once_each():
    """Every texel of a face is reached by the direction through its centre (s, t within
    the face, none mirrored out of it)."""
    n = 8
    for index, (axis, sign) in enumerate(environment._FACE_ORDER):
        image = np.arange(n * n, dtype=float).reshape(n, n, 1).repeat(3, axis=2)
        faces = [np.full((n, n, 3), -1.0) for _ in range(6)]
        faces[index] = image
        (s_axis, s_sign), (t_axis, t_sign) = environment._CUBE_FACES[(axis, sign)]
        s, t = np.meshgrid((np.arange(n) + 0.5) / n * 2 - 1, (np.arange(n) + 0.5) / n * 2 - 1)
        d = np.zeros((n * n, 3))
        d[:, axis] = sign
        d[:, s_axis] = s_sign * s.ravel()
        d[:, t_axis] = t_sign * t.ravel()
        got = environment.sample_cube_faces(faces, d)[:, 0]
        np.testing.assert_array_equal(np.sort(got), np.arange(n * n))


def test_the_studio_is_lit_from_above_and_grey():
    up, front = np.array([0.0, 0.0, 1.0]), np.array([0.0, 1.0, 0.0])
    directions = environment.lat_long_directions(64, 32, np.eye(3)).reshape(-1, 3)
    colours = environment.studio_colour(directions, up, front)
    assert np.all(colours[:, 0] == colours[:, 1]) and np.all(colours[:, 1] == colours[:, 2])
    assert colours.min() >= environment.STUDIO_FLOOR - 1e-9 and colours.max() <= 1.0
    above = colours[directions @ up > 0.5, 0]
    below = colours[directions @ up < -0.5, 0]
    assert above.mean() > below.mean() and below.max() < environment.STUDIO_HORIZON

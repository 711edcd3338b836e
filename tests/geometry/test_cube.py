"""The seed's orientation chain, mapped once from Performer's frame to VTK's."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from pvenvmap.geometry import cube

unit_quaternions = st.lists(st.floats(-1, 1), min_size=4, max_size=4).filter(
    lambda q: np.linalg.norm(q) > 0.1
)


def test_performer_rotation_is_counter_clockwise_row_vector_form():
    # Performer's +Y (forward) turned 90 degrees about +Z points to -X.
    assert np.allclose(np.array([0, 1, 0]) @ cube.performer_rotation(90, (0, 0, 1)), [-1, 0, 0])


def test_frame_mapping_performer_to_vtk_eye():
    # Performer channel: forward +Y, up +Z.  VTK eye: forward -Z, up +Y.
    assert np.allclose(cube.PERFORMER_TO_EYE @ [0, 1, 0], [0, 0, -1])
    assert np.allclose(cube.PERFORMER_TO_EYE @ [0, 0, 1], [0, 1, 0])
    assert np.allclose(cube.PERFORMER_TO_EYE @ [1, 0, 0], [1, 0, 0])
    assert np.isclose(np.linalg.det(cube.PERFORMER_TO_EYE), 1.0)


def test_faces_look_where_the_seed_says():
    frames = {f.name: f for f in cube.face_frames()}
    # front looks back at the viewer, back looks where the viewer looks
    assert np.allclose(frames["front"].forward, [0, 0, 1])
    assert np.allclose(frames["back"].forward, [0, 0, -1])
    # left/right are the front face's own left and right: it faces the
    # viewer, so its left is the viewer's right (+x eye)
    assert np.allclose(frames["left"].forward, -frames["front"].right)
    assert np.allclose(frames["right"].forward, frames["front"].right)
    assert np.allclose(frames["top"].forward, [0, 1, 0])
    assert np.allclose(frames["bottom"].forward, [0, -1, 0])
    # the four side channels keep the viewer's up; top's up is away from the viewer
    for name in ("front", "left", "back", "right"):
        assert np.allclose(frames[name].up, [0, 1, 0])
    assert np.allclose(frames["top"].up, [0, 0, -1])
    assert np.allclose(frames["bottom"].up, [0, 0, 1])


def test_faces_cover_all_six_directions_with_right_handed_frames():
    frames = cube.face_frames()
    forwards = np.array([f.forward for f in frames])
    assert np.allclose(np.abs(forwards).sum(axis=0), 2.0)
    for f in frames:
        assert np.allclose(np.cross(f.forward, f.up), f.right)


@settings(max_examples=50, deadline=None)
@given(unit_quaternions)
def test_world_frames_follow_any_view_matrix(q):
    rotation = Rotation.from_quat(q).as_matrix()
    view = np.eye(4)
    view[:3, :3] = rotation.T  # world -> eye
    view[:3, 3] = [1.0, -2.0, 3.0]
    eye_to_world = cube.eye_to_world_from_view_matrix(view)
    assert np.allclose(eye_to_world, rotation, atol=1e-9)
    world = cube.face_frames(eye_to_world)
    for eye_frame, world_frame in zip(cube.face_frames(), world, strict=True):
        # a face's world direction, seen through the view matrix, is its eye direction
        assert np.allclose(view[:3, :3] @ world_frame.forward, eye_frame.forward, atol=1e-9)
        assert np.allclose(view[:3, :3] @ world_frame.up, eye_frame.up, atol=1e-9)


@settings(max_examples=100, deadline=None)
@given(
    st.lists(st.floats(-1, 1), min_size=3, max_size=3).filter(lambda v: np.linalg.norm(v) > 1e-3),
    st.sampled_from([cube.fov_scale(64), cube.fov_scale(16, 2.0)]),
)
def test_atlas_lookup_round_trips(direction, scale):
    # With the widened field of view every slot keeps a margin, so even a
    # direction on a cube edge maps inside one slot, never onto a border.
    d = np.asarray(direction) / np.linalg.norm(direction)
    uv = cube.direction_to_atlas(d[None], scale)
    assert np.all((uv >= 0) & (uv <= 1))
    assert np.allclose(cube.atlas_to_direction(uv, scale)[0], d, atol=1e-9)


def test_atlas_slots_are_tight_2x3():
    centres = cube.direction_to_atlas([f.forward for f in cube.face_frames()])
    expected = [((i % 3 + 0.5) / 3, (i // 3 + 0.5) / 2) for i in range(6)]
    assert np.allclose(centres, expected)


def test_widened_field_of_view_leaves_the_margin():
    scale = cube.fov_scale(64)
    edge = cube.atlas_coordinates(np.array([0]), np.array([[1.0, 0.0]]), scale)
    # the 90-degree edge lands one texel inside the 64-texel face
    assert np.isclose(edge[0, 0] * 3 * 64, 63.0)
    assert cube.view_angle_degrees(scale) > 90.0
    with pytest.raises(ValueError, match="face_size"):
        cube.fov_scale(2)

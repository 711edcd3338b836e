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


vectors = st.lists(st.floats(-10, 10), min_size=3, max_size=3)


@settings(max_examples=200, deadline=None)
@given(unit_quaternions, st.floats(-1, 1), st.floats(-1, 1), st.floats(1.0, 1.2))
def test_a_faces_cone_holds_every_direction_of_its_frustum(q, a, b, scale):
    # a direction through the face's image plane at (a, b) of its half-width
    frame = cube.face_frames(Rotation.from_quat(q).as_matrix())[0]
    direction = frame.forward + scale * (a * frame.right + b * frame.up)
    cosine = direction @ frame.forward / np.linalg.norm(direction)
    assert np.arccos(min(cosine, 1.0)) <= cube.face_half_angle(scale) + 1e-12


@settings(max_examples=300, deadline=None)
@given(vectors, vectors, st.floats(0.01, 5), st.floats(0.05, 3.0), vectors)
def test_cone_meets_every_sphere_it_reaches_and_none_it_misses(apex, axis, radius, half, offset):
    apex, axis, offset = (np.asarray(v, dtype=float) for v in (apex, axis, offset))
    if np.linalg.norm(axis) < 1e-3:
        return
    axis = axis / np.linalg.norm(axis)
    centre = apex + offset
    meets = cube.cone_meets_spheres(apex, axis, half, centre[None], [radius])[0]
    # the sphere's point nearest the cone's axis ray decides, sampled densely
    directions = np.random.default_rng(0).normal(size=(4000, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    points = centre + radius * directions * np.random.default_rng(1).random((4000, 1)) ** (1 / 3)
    rel = points - apex
    norms = np.linalg.norm(rel, axis=1)
    inside = (rel @ axis) >= norms * np.cos(half) - 1e-12
    if inside.any():
        assert meets  # a point of the sphere lies in the cone: never culled
    distance = np.linalg.norm(offset)
    if distance > radius:
        gap = np.arccos(np.clip(offset @ axis / distance, -1, 1)) - np.arcsin(radius / distance)
        if gap > half + 1e-9:
            assert not meets  # wholly outside: left out


def test_spheres_not_finite_or_around_the_apex_always_meet():
    centres, radii = cube.bounding_spheres(
        [[-1, 1, -1, 1, -1, 1], [0, np.inf, 0, 1, 0, 1], [5, 6, 5, 6, 5, 6]]
    )
    meets = cube.cone_meets_spheres((0, 0, 0), (0, 0, -1), 0.1, centres, radii)
    assert meets.tolist() == [True, True, False]


@settings(max_examples=300, deadline=None)
@given(
    unit_quaternions,
    st.integers(0, 5),
    st.lists(st.floats(-6, 6), min_size=3, max_size=3),
    st.lists(st.floats(0.01, 4), min_size=3, max_size=3),
    st.floats(1.0, 1.2),
)
def test_a_face_meets_every_box_with_a_point_in_its_view(q, face, centre, extent, scale):
    frame = cube.face_frames(Rotation.from_quat(q).as_matrix())[face]
    centre, extent = np.asarray(centre), np.asarray(extent)
    box = np.ravel(np.column_stack([centre - extent, centre + extent]))
    meets = cube.faces_meet_boxes(np.zeros(3), [frame], scale, box[None])[0, 0]
    points = centre + extent * np.random.default_rng(0).uniform(-1, 1, (3000, 3))
    ahead = points @ frame.forward
    seen = (
        (ahead > 0)
        & (np.abs(points @ frame.right) <= scale * ahead)
        & (np.abs(points @ frame.up) <= scale * ahead)
    )
    if seen.any():
        assert meets  # a point of the box in the face's view: the face is drawn


def test_a_face_leaves_out_boxes_behind_or_beside_it_and_keeps_those_not_finite():
    front = cube.face_frames()[0]  # looks along +z
    boxes = [
        [-1, 1, -1, 1, -5, -4],  # behind
        [5, 6, -1, 1, 1, 2],  # beyond its right side
        [-8, 8, -8, 8, -1, -0.5],  # a floor below the apex, wide: behind
        [-8, 8, -8, 8, -1, 0.5],  # the same reaching above it
        [0, np.inf, 0, 1, 0, 1],
    ]
    assert cube.faces_meet_boxes((0, 0, 0), [front], 1.0, boxes)[0].tolist() == [
        False,
        False,
        False,
        True,
        True,
    ]

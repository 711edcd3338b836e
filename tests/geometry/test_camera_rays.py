"""The pixels a box can cover on screen (:func:`pvenvmap.geometry.camera_rays.screen_rect`):
every point of the box in front of the eye projects inside the rectangle; and the
projection narrowed to such a rectangle (:func:`~pvenvmap.geometry.camera_rays.rect_projection`)."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from pvenvmap.geometry import camera_rays
from pvenvmap.geometry.camera_rays import screen_rect

VIEWPORT = (10, 20, 320, 240)


def _look_at(eye, target, view_angle_deg=30.0, aspect=320 / 240, near=0.01, far=100.0):
    """World to normalised-device matrix of a perspective camera (OpenGL's)."""
    forward = np.asarray(target, float) - eye
    forward /= np.linalg.norm(forward)
    up = np.array([0.0, 0.0, 1.0]) if abs(forward[2]) < 0.9 else np.array([0.0, 1.0, 0.0])
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    view = np.eye(4)
    view[:3, :3] = np.vstack([right, up, -forward])
    view[:3, 3] = -view[:3, :3] @ eye
    f = 1.0 / np.tan(np.radians(view_angle_deg) / 2.0)
    projection = np.zeros((4, 4))
    projection[0, 0], projection[1, 1] = f / aspect, f
    projection[2, 2] = (far + near) / (near - far)
    projection[2, 3] = 2.0 * far * near / (near - far)
    projection[3, 2] = -1.0
    return projection @ view


def _pixels(points, matrix, viewport):
    clip = np.column_stack([points, np.ones(len(points))]) @ matrix.T
    front = clip[:, 3] > 0
    ndc = clip[front, :2] / clip[front, 3:]
    inside = np.all(np.abs(ndc) <= 1.0, axis=1)
    x0, y0, w, h = viewport
    return np.column_stack([x0 + (ndc[inside, 0] + 1) / 2 * w, y0 + (ndc[inside, 1] + 1) / 2 * h])


@settings(max_examples=60, deadline=None)
@given(
    centre=st.tuples(*[st.floats(-3.0, 3.0)] * 3),
    half=st.tuples(*[st.floats(0.01, 1.0)] * 3),
    eye=st.tuples(*[st.floats(-8.0, 8.0)] * 3),
)
def test_every_visible_point_of_the_box_is_inside_its_rectangle(centre, half, eye):
    eye = np.asarray(eye)
    if np.linalg.norm(eye) < 5.0:
        eye = eye / max(np.linalg.norm(eye), 1e-6) * 5.0 + 0.1
    matrix = _look_at(eye, np.zeros(3))
    c, h = np.asarray(centre), np.asarray(half)
    bounds = np.ravel(np.column_stack([c - h, c + h]))
    x0, y0, w, hh = screen_rect(bounds, matrix, VIEWPORT)
    assert VIEWPORT[0] <= x0 and x0 + w <= VIEWPORT[0] + VIEWPORT[2]
    assert VIEWPORT[1] <= y0 and y0 + hh <= VIEWPORT[1] + VIEWPORT[3]
    points = c + h * np.random.default_rng(0).uniform(-1.0, 1.0, (2000, 3))
    pixels = _pixels(points, matrix, VIEWPORT)
    assert np.all(pixels[:, 0] >= x0) and np.all(pixels[:, 0] <= x0 + w)
    assert np.all(pixels[:, 1] >= y0) and np.all(pixels[:, 1] <= y0 + hh)


def test_a_box_round_the_eye_covers_the_whole_viewport_and_one_out_of_view_nothing():
    matrix = _look_at(np.array([5.0, 0.0, 0.0]), np.zeros(3))
    around = (4.0, 6.0, -1.0, 1.0, -1.0, 1.0)
    assert screen_rect(around, matrix, VIEWPORT) == VIEWPORT
    behind = (8.0, 9.0, -0.5, 0.5, -0.5, 0.5)
    assert screen_rect(behind, matrix, VIEWPORT) == VIEWPORT  # behind the eye: no rectangle
    aside = (0.0, 0.5, 40.0, 41.0, -0.5, 0.5)  # far off to one side, in front
    assert screen_rect(aside, matrix, VIEWPORT, pad=0)[2] == 0
    small = screen_rect((-0.1, 0.1, -0.1, 0.1, -0.1, 0.1), matrix, VIEWPORT, pad=0)
    assert 0 < small[2] < 40 and 0 < small[3] < 40


@settings(max_examples=200, deadline=None)
@given(
    st.tuples(st.integers(0, 300), st.integers(0, 300), st.integers(1, 900), st.integers(1, 900)),
    st.floats(0, 1),
    st.floats(0, 1),
    st.floats(0, 1),
    st.floats(0, 1),
)
def test_a_narrowed_projection_puts_each_target_pixel_where_the_viewports_was(
    viewport, fx, fy, fw, fh
):
    vx, vy, vw, vh = viewport
    width, height = max(1, round(fw * vw)), max(1, round(fh * vh))
    x0, y0 = vx + round(fx * (vw - width)), vy + round(fy * (vh - height))
    m = camera_rays.rect_projection((x0, y0, width, height), viewport)
    i, j = np.meshgrid(np.arange(width), np.arange(height))
    # the viewport's pixel (x0 + i, y0 + j)'s centre in its normalised device coordinates
    ndc = np.stack(
        [2 * (x0 + i + 0.5 - vx) / vw - 1, 2 * (y0 + j + 0.5 - vy) / vh - 1], axis=-1
    ).reshape(-1, 2)
    points = np.column_stack([ndc, np.full(len(ndc), 0.3), np.ones(len(ndc))])
    narrowed = points @ m.T
    target = np.stack([2 * (i + 0.5) / width - 1, 2 * (j + 0.5) / height - 1], -1).reshape(-1, 2)
    np.testing.assert_allclose(narrowed[:, :2], target, atol=1e-9)
    np.testing.assert_array_equal(narrowed[:, 2:], points[:, 2:])  # depth and w untouched


coordinate = st.floats(min_value=-10.0, max_value=10.0)
# a ray's direction is a unit vector's: a component is 0 (parallel to a slab) or not tiny
component = (
    st.sampled_from([0.0])
    | st.floats(min_value=1e-3, max_value=3.0)
    | st.floats(min_value=1e-3, max_value=3.0).map(lambda v: -v)
)


@settings(max_examples=300, deadline=None)
@given(
    st.tuples(coordinate, coordinate, coordinate),
    st.tuples(st.floats(0.0, 5.0), st.floats(0.0, 5.0), st.floats(0.0, 5.0)),
    st.tuples(coordinate, coordinate, coordinate),
    st.tuples(component, component, component).filter(lambda d: any(d)),
    st.floats(min_value=-30.0, max_value=30.0),
)
def test_a_ray_is_in_the_box_exactly_over_its_span(low, size, origin, direction, t):
    """What bounds the search (localized's pvenvmapLeaves): every point of the line
    between ``enter`` and ``leave`` is in the box and none outside that stretch, also for
    directions parallel to a slab."""
    bounds = np.column_stack([low, np.add(low, size)]).ravel()
    enter, leave = camera_rays.ray_box_span([origin], [direction], bounds)
    point = np.add(origin, t * np.asarray(direction))
    b = bounds.reshape(3, 2)
    # a little inside / outside of each slab, against rounding at the walls
    scale = 1e-9 * (1.0 + np.abs(point).max())
    inside = np.all((point >= b[:, 0] + scale) & (point <= b[:, 1] - scale))
    outside = np.any((point < b[:, 0] - scale) | (point > b[:, 1] + scale))
    if inside:
        assert enter[0] <= t <= leave[0]
    if outside:
        assert not (enter[0] + 1e-9 < t < leave[0] - 1e-9) or enter[0] > leave[0]


def test_a_ray_that_misses_the_box_or_starts_beyond_it_never_meets_it():
    bounds = (-1, 1, -1, 1, -1, 1)
    enter, leave = camera_rays.ray_box_span(
        [(0, 5, 0), (0, 0, 3), (0, 0, 0)], [(1, 0, 0), (0, 0, 1), (0, 0, -1)], bounds
    )
    assert enter[0] > leave[0]  # parallel to the box's y slab, outside it
    assert leave[1] < 0  # above the box, going up
    assert enter[2] == -1 and leave[2] == 1


@settings(max_examples=100, deadline=None)
@given(
    st.tuples(coordinate, coordinate, coordinate),
    st.tuples(st.floats(0.0, 5.0), st.floats(0.0, 5.0), st.floats(0.0, 5.0)),
    st.tuples(coordinate, coordinate, coordinate),
    st.floats(min_value=0.0, max_value=2 * np.pi),
)
def test_a_box_about_a_point_in_a_turned_frame_holds_every_corner(low, size, centre, angle):
    bounds = np.column_stack([low, np.add(low, size)]).ravel()
    c, s = np.cos(angle), np.sin(angle)
    frame = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    about = camera_rays.bounds_about(bounds, centre, frame).reshape(3, 2)
    corners = np.stack(np.meshgrid(*bounds.reshape(3, 2), indexing="ij"), -1).reshape(-1, 3)
    local = (corners - centre) @ frame  # the map frame's coordinates of each corner
    assert np.all(local >= about[:, 0] - 1e-9) and np.all(local <= about[:, 1] + 1e-9)
    np.testing.assert_allclose(
        camera_rays.bounds_about(bounds, centre, np.eye(3)).reshape(3, 2),
        bounds.reshape(3, 2) - np.asarray(centre)[:, None],
    )

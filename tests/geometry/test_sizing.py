"""Sizing: one rounding rule, one angular size, every size fitted to what shows."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pvenvmap.geometry import sizing

finite = st.floats(min_value=1e-3, max_value=1e6, allow_nan=False)


@given(finite)
def test_power_of_two_at_least_is_the_smallest_power_of_two_not_below(x):
    p = sizing.power_of_two_at_least(x)
    assert p & (p - 1) == 0 and p >= x
    assert p == 1 or p / 2 < x


@given(st.integers(min_value=0, max_value=40))
def test_power_of_two_at_least_is_exact_on_powers_and_just_above(k):
    assert sizing.power_of_two_at_least(2**k) == 2**k
    # a float a hair above a power of two, which log2 rounds down
    assert sizing.power_of_two_at_least(math.nextafter(2.0**k, math.inf)) == 2 ** (k + 1)


@given(st.floats(min_value=64.0, max_value=1024.0), st.floats(min_value=1.0, max_value=1.5))
def test_auto_face_size_holds_what_shows_within_an_octave(diameter, zoom):
    size = sizing.auto_face_size(diameter)
    assert size & (size - 1) == 0  # a power of two: zooming changes it at few steps
    assert diameter / 2 <= size < diameter
    assert sizing.auto_face_size(diameter * zoom) >= size  # zooming in never coarsens it


def test_auto_face_size_keeps_to_its_floor_and_cap():
    assert sizing.auto_face_size(10.0) == 32 and sizing.auto_face_size(1e5) == 512
    # the camera inside the bounding sphere: the reflector can fill the view
    assert sizing.auto_face_size(math.inf) == 512 and sizing.auto_face_size(math.nan) == 32


@given(st.sampled_from([32, 64, 128, 256, 512]), st.floats(min_value=1.0, max_value=1e4))
def test_map_size_is_twice_the_face_at_most_and_no_more_than_shows(face, diameter):
    size = sizing.map_size(face, screen_diameter=diameter)
    assert size & (size - 1) == 0 and size <= 2 * face
    assert size >= min(2 * face, max(diameter, sizing.MIN_MAP))
    assert sizing.map_size(face, screen_diameter=math.inf) == 2 * face


@given(
    st.floats(min_value=0.1, max_value=10.0),
    st.floats(min_value=1.01, max_value=100.0),
    st.floats(min_value=10.0, max_value=90.0),
)
def test_screen_diameter_is_the_projected_silhouette(radius, distance_in_radii, view_angle):
    """The silhouette's half angle asin(r / d), projected through the view angle."""
    distance = radius * distance_in_radii
    got = sizing.screen_diameter(
        (0, 0, distance), (0, 0, 0), radius, height=480, view_angle=view_angle
    )
    # the silhouette circle's edge as a projected point
    half = math.asin(radius / distance)
    edge = math.tan(half) / math.tan(math.radians(view_angle) / 2)
    assert got == pytest.approx(480 * edge)


def test_screen_diameter_from_inside_and_in_parallel_projection():
    assert sizing.screen_diameter((0, 0, 0.5), (0, 0, 0), 1.0, height=100, view_angle=30) == (
        math.inf
    )
    parallel = sizing.screen_diameter(
        (0, 0, 50), (0, 0, 0), 1.0, height=100, view_angle=30, parallel_scale=2.0
    )
    assert parallel == 50.0


def test_face_pixels_across_uses_the_same_angular_size():
    assert sizing.face_pixels_across((0, 0, 0), (-1, 1, -1, 1, -1, 1), 64) == math.inf
    near = sizing.face_pixels_across((0, 0, 0), (9, 11, -1, 1, -1, 1), 64)
    far = sizing.face_pixels_across((0, 0, 0), (99, 101, -1, 1, -1, 1), 64)
    assert near > 5 * far > 0
    radius = math.sqrt(3.0)  # the box's bounding sphere
    half = sizing.sphere_half_angle((0, 0, 0), (10, 0, 0), radius)
    assert near == pytest.approx(2 * half / (math.pi / 2) * 64)


@given(st.floats(min_value=0.0, max_value=1e5), st.sampled_from([32, 64, 256, 1024, 4096]))
def test_proxy_divisions_follow_the_face_and_round_like_every_size(across, face):
    divisions = sizing.proxy_divisions(across, face)
    assert divisions & (divisions - 1) == 0
    assert 8 <= divisions <= sizing.MAX_PROXY_DIVISIONS
    cells = max(min(across, face) / 2.0, 8.0)
    assert divisions == min(sizing.power_of_two_at_least(cells), sizing.MAX_PROXY_DIVISIONS)


def test_clipping_range_holds_every_box_seen_from_the_corner_of_a_face():
    boxes = [(2, 3, -1, 1, -1, 1), (-40, -39, 5, 6, 0, 1)]
    near, far = sizing.clipping_range((0, 0, 0), boxes, scale=1.1)
    corners = np.array([[3, 1, 1], [-40, 6, 1]], float)
    assert far >= np.linalg.norm(corners, axis=1).max()
    nearest = 2.0  # the first box's face
    assert near <= nearest / math.sqrt(1 + 2 * 1.1**2)
    assert sizing.clipping_range((0, 0, 0), []) == (1e-3, 1.0)


@settings(max_examples=60, deadline=None)
@given(
    offset=st.floats(-1e7, 1e7),
    scale=st.floats(1e-3, 1e3),
    seed=st.integers(0, 2**16),
)
def test_the_bounding_radius_of_single_precision_points_is_exact_enough(offset, scale, seed):
    """Within a thousandth of the radius the points had in double, wherever they lie."""
    rng = np.random.default_rng(seed)
    points = (offset + scale * rng.normal(size=(500, 3))).astype(np.float32)
    centre = 0.5 * (points.min(axis=0).astype(float) + points.max(axis=0).astype(float))
    exact = float(np.max(np.linalg.norm(points.astype(float) - centre, axis=1)))
    assert sizing.bounding_radius(points, centre) == pytest.approx(exact, rel=1e-3)
    assert sizing.bounding_radius(points.astype(float), centre) == pytest.approx(exact, rel=1e-12)
    assert sizing.bounding_radius(np.zeros((0, 3), np.float32), centre) == 0.0


@settings(max_examples=200, deadline=None)
@given(
    st.tuples(st.integers(1, 2000), st.integers(1, 2000)),
    st.tuples(st.integers(0, 2000), st.integers(0, 2000)),
    st.booleans(),
)
def test_storage_holds_what_is_needed_and_a_shared_one_never_shrinks(needed, held, shrink):
    size = sizing.storage_size(needed, held, shrink=shrink)
    assert size[0] >= needed[0] and size[1] >= needed[1]
    if not shrink:
        assert size[0] >= held[0] and size[1] >= held[1]
    # kept while it holds what is needed and is not four times too large
    if (
        needed[0] <= held[0]
        and needed[1] <= held[1]
        and 4 * needed[0] * needed[1] >= held[0] * held[1]
    ):
        assert size == held


def test_the_captured_boxes_are_the_props_own_padded_by_two_texels_at_their_distance():
    boxes = [(2, 3, -1, 1, -1, 1), None, (1, -1, 0, 0, 0, 0), (-40, -39, 5, 6, 0, 1)]
    held = sizing.captured_boxes(boxes, (0, 0, 0), texel_angle=0.01)
    assert held.shape == (2, 6)  # a skybox's None and an empty box hold nothing
    far_corners = np.array([[3, 1, 1], [-40, 6, 1]], float)
    pad = 2 * 0.01 * np.linalg.norm(far_corners, axis=1)
    for box, own, p in zip(held, [boxes[0], boxes[3]], pad, strict=True):
        expected = np.asarray(own, float).reshape(3, 2) + np.array([-p, p])
        np.testing.assert_allclose(box.reshape(3, 2), expected, atol=1e-4)
    assert sizing.captured_boxes([None], (0, 0, 0), texel_angle=0.01).shape == (0, 6)


@settings(max_examples=40, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.floats(-50, 50),
            st.floats(-50, 50),
            st.floats(-50, 50),
            st.floats(0, 10),
            st.floats(0, 10),
            st.floats(0, 10),
        ),
        min_size=1,
        max_size=80,
    ),
    st.integers(1, 8),
)
def test_merged_boxes_hold_every_prop_and_are_no_more_than_asked(props, count):
    bounds = [(x, x + dx, y, y + dy, z, z + dz) for x, y, z, dx, dy, dz in props]
    held = sizing.captured_boxes(bounds, (0, 0, 0), texel_angle=0.0, count=count)
    assert 1 <= len(held) <= count
    for b in np.asarray(bounds).reshape(-1, 3, 2):
        inside = np.all(held.reshape(-1, 3, 2)[:, :, 0] <= b[:, 0] + 1e-9, axis=1) & np.all(
            held.reshape(-1, 3, 2)[:, :, 1] >= b[:, 1] - 1e-9, axis=1
        )
        assert inside.any(), (b, held)


def test_boxes_are_merged_where_that_adds_least_surface():
    """A floor and two objects on it, one above the other far off: asked for two boxes,
    the stacked pair shares one, the sky above the floor stays outside both."""
    floor = (-10, 10, -10, 10, -1, -1)
    stacked = [(5, 6, 5, 6, 0, 1), (5, 6, 5, 6, 1, 2)]
    held = sizing.captured_boxes([floor, *stacked], (0, 0, 0), texel_angle=0.0, count=2)
    np.testing.assert_allclose(
        sorted(held.tolist()), sorted([floor, (5, 6, 5, 6, 0, 2)]), atol=1e-4
    )


def test_a_box_of_wide_points_or_lines_is_padded_by_half_their_width_besides():
    bounds = [(2, 3, -1, 1, -1, 1), (-40, -39, 5, 6, 0, 1)]
    plain = sizing.captured_boxes(bounds, (0, 0, 0), texel_angle=0.01)
    wide = sizing.captured_boxes(bounds, (0, 0, 0), texel_angle=0.01, widths=[20.0, 0.0])
    far_corner = np.linalg.norm([3, 1, 1])
    np.testing.assert_allclose(wide[0] - plain[0], 10 * 0.01 * far_corner * np.array([-1, 1] * 3))
    np.testing.assert_allclose(wide[1], plain[1])
    # merged, a box takes its widest prop's
    one = sizing.captured_boxes(bounds, (0, 0, 0), texel_angle=0.01, widths=[20.0, 0.0], count=1)
    assert one[0, 0] < -40 - 10 * 0.01 * np.linalg.norm([40, 6, 1]) + 1e-9

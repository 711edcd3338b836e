"""The depths the search reads are the capture's own depth buffer, undone to eye depths."""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv
from hypothesis import given, settings
from hypothesis import strategies as st

import pvenvmap  # noqa: F401  (dynamic_reflection=)
from pvenvmap.geometry import cube
from pvenvmap.render.depth_maps import eye_depth

pytestmark = pytest.mark.filterwarnings("ignore::pvenvmap.ReflectionAccuracyWarning")


@settings(max_examples=200, deadline=None)
@given(
    near=st.floats(1e-3, 10.0),
    ratio=st.floats(2.0, 1e5),
    where=st.floats(0.0, 1.0),
)
def test_eye_depth_undoes_the_perspective_projection(near, ratio, where):
    far = near * ratio
    z = near + where * (far - near)
    # the window depth OpenGL's perspective projection gives an eye depth z
    ndc = (far + near) / (far - near) - 2.0 * far * near / ((far - near) * z)
    stored = 0.5 * ndc + 0.5
    assert eye_depth(min(stored, np.nextafter(1.0, 0.0)), near, far) == pytest.approx(z, rel=1e-6)


def test_the_far_plane_is_nothing_captured():
    assert np.isinf(eye_depth(1.0, 0.1, 10.0)) and eye_depth(0.0, 0.1, 10.0) == pytest.approx(0.1)


def _depth_towards(depths, capture, direction) -> float:
    """The eye depth a layer holds in a world direction (the faces in world orientation)."""
    u, v = cube.direction_to_atlas([direction], capture.scale, cube.face_frames(np.eye(3)))[0]
    stored = depths.target.read_depth()[::-1]  # row 0 at the bottom, as v counts
    height, width = stored.shape
    return float(eye_depth(stored[int(v * height), int(u * width)], depths.near, depths.far))


def _wall_depths(method) -> np.ndarray:
    depths = method.distance
    return eye_depth(depths.target.read_depth(), depths.near, depths.far)


@pytest.mark.parametrize("material", [{}, {"pbr": True, "metallic": 1.0, "roughness": 0.4}])
def test_the_search_reads_the_finished_capture_until_the_next_one_is(material):
    """A wall 2 units out along +x fills the +x face at eye depth 2.  Moved to 3 with the
    update sliced over three frames, the depths shown stay the finished capture's until the
    new one is complete, for a mirror map and a rough one (whose map is a convolution of
    the atlas: its depths are kept apart)."""
    pl = pv.Plotter(off_screen=True, window_size=(200, 160))
    try:
        wall = pl.add_mesh(
            pv.Plane(center=(2.0, 0.0, 0.0), direction=(-1, 0, 0), i_size=40, j_size=40),
            color="red",
        )
        options = {"method": "localized", "resolution": 32, "faces_per_frame": 2}
        mirror = pl.add_mesh(pv.Sphere(radius=0.5), dynamic_reflection=options, **material)
        pl.camera_position = [(0.0, -4.0, 1.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
        reflection = pl.reflections[mirror]
        pl.screenshot()  # the first frame: a render before it draws nothing
        for _ in range(2):
            pl.render()
        assert reflection.captures == 1
        face = 32 * 32
        z = _wall_depths(reflection.method)
        assert np.sum(np.abs(z - 2.0) < 0.02) >= 0.95 * face
        assert np.nanmin(np.where(np.isfinite(z), z, np.nan)) > 0.5  # the mirror is hidden
        wall.position = (1.0, 0.0, 0.0)
        for _ in range(2):
            pl.render()
            assert reflection.captures == 1, "the update is sliced over three frames"
            z = _wall_depths(reflection.method)
            assert np.sum(np.abs(z - 2.0) < 0.02) >= 0.95 * face
            assert np.sum(np.abs(z - 3.0) < 0.03) == 0
        pl.render()
        assert reflection.captures == 2
        z = _wall_depths(reflection.method)
        assert np.sum(np.abs(z - 3.0) < 0.03) >= 0.95 * face
        assert np.sum(np.abs(z - 2.0) < 0.02) == 0
    finally:
        pl.close()


@pytest.mark.parametrize("culling", ["none", "back"])
def test_the_shell_is_the_near_objects_far_sides_drawn_by_the_objects_themselves(culling):
    """A cube 2.5 to 3.5 units out along +x, near the mirror: the main layer holds its near
    face, the shell layer its far side, drawn by the cube's own actor with its front faces
    culled, whatever its property culls, and left as it was (no modification, no
    observer)."""
    pl = pv.Plotter(off_screen=True, window_size=(200, 160))
    try:
        cube = pl.add_mesh(pv.Cube(center=(3.0, 0.0, 0.0)), color="red", culling=culling)
        mirror = pl.add_mesh(pv.Sphere(radius=0.5), dynamic_reflection={"method": "localized"})
        stamps = (cube.GetMTime(), cube.GetProperty().GetMTime())
        pl.screenshot()
        method = pl.reflections[mirror].method
        assert method.shell_capture.props == [cube]
        # along +x: the near face in the main layer, the far one in the shell
        assert _depth_towards(method.distance, method.capture, (1, 0, 0)) == pytest.approx(2.5)
        shell = method.shell_distance
        assert _depth_towards(shell, method.shell_capture, (1, 0, 0)) == pytest.approx(3.5)
        z_shell = eye_depth(shell.target.read_depth(), shell.near, shell.far)
        assert np.max(z_shell[np.isfinite(z_shell)]) == pytest.approx(3.5, abs=1e-3)
        assert (cube.GetMTime(), cube.GetProperty().GetMTime()) == stamps
        mapper = cube.GetMapper().GetPolyDataMapper()
        assert not mapper.HasObserver("UpdateShaderEvent")
    finally:
        pl.close()

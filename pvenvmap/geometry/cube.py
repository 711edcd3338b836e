"""Cube-face orientation and the 2x3 face atlas (pure numpy, no VTK).

The seed (SGI Performer's EnvMap demo) orients the six capture channels with a
chain of ``preRot`` calls applied to the viewing channel's matrix.  Performer
uses row vectors (``v' = v @ M``) and a channel frame that looks along +Y with
+Z up; VTK's camera looks along -Z of view coordinates with +Y up.  This
module replays the seed's chain literally in Performer's frame and converts it
to VTK eye coordinates in exactly one place, :data:`PERFORMER_TO_EYE`.

Eye coordinates throughout pvenvmap are VTK view coordinates: +x to the right
of the screen, +y up, +z towards the viewer.

Examples
--------
>>> from pvenvmap.geometry import cube
>>> cube.FACE_NAMES
('front', 'left', 'back', 'right', 'top', 'bottom')
>>> cube.face_frames()[0].forward  # the front face looks back at the viewer
array([0., 0., 1.])
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np

if TYPE_CHECKING:
    from collections.abc import Sequence

    from numpy.typing import ArrayLike


FACE_NAMES = ("front", "left", "back", "right", "top", "bottom")
"""Faces in the seed's order; also their slot order in the atlas."""

ATLAS_COLUMNS = 3
ATLAS_ROWS = 2

# Performer channel/view frame (x right, y forward, z up) -> VTK eye frame
# (x right, y up, z towards the viewer).  Columns are the images of the
# Performer basis vectors.  This is the only place the two frames meet.
PERFORMER_TO_EYE = np.array(
    [
        [1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, -1.0, 0.0],
    ]
)


class FaceFrame(NamedTuple):
    """Orientation of one capture camera.

    Attributes
    ----------
    name : str
        The seed's channel name.
    forward, up, right : (3,) float
        Unit vectors: where the face camera looks, its image's up and right
        directions.  ``right == cross(forward, up)``.
    """

    name: str
    forward: np.ndarray
    up: np.ndarray
    right: np.ndarray


def performer_rotation(angle_degrees: float, axis) -> np.ndarray:
    """Performer's ``makeRot`` in row-vector form.

    Parameters
    ----------
    angle_degrees : float
        Counter-clockwise angle about ``axis`` (right-hand rule).
    axis : (3,) float
        Rotation axis; normalised here.

    Returns
    -------
    (3, 3) float
        ``R`` such that ``v @ R`` is ``v`` rotated.
    """
    axis = np.asarray(axis, dtype=float)
    axis = axis / np.linalg.norm(axis)
    x, y, z = axis
    c = np.cos(np.radians(angle_degrees))
    s = np.sin(np.radians(angle_degrees))
    cross = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    column_form = c * np.eye(3) + s * cross + (1.0 - c) * np.outer(axis, axis)
    return column_form.T


def seed_channel_matrices() -> dict[str, np.ndarray]:
    """Replay the seed's ``preRot`` chain.

    Returns
    -------
    dict of str to (3, 3) float
        For each face, the rotation part of its channel matrix relative to
        the viewing channel, row-vector form: row 0 is the channel's right,
        row 1 its forward, row 2 its up, in the viewer's Performer frame.
    """
    matrix = np.eye(3)

    def pre_rot(angle, x, y, z):
        nonlocal matrix
        matrix = performer_rotation(angle, (x, y, z)) @ matrix
        return matrix.copy()

    channels = {}
    channels["front"] = pre_rot(180.0, 0.0, 0.0, 1.0)
    channels["left"] = pre_rot(90.0, 0.0, 0.0, 1.0)
    channels["back"] = pre_rot(90.0, 0.0, 0.0, 1.0)
    channels["right"] = pre_rot(90.0, 0.0, 0.0, 1.0)
    pre_rot(90.0, 1.0, 0.0, 0.0)
    channels["top"] = pre_rot(90.0, 0.0, 1.0, 0.0)
    channels["bottom"] = pre_rot(180.0, 1.0, 0.0, 0.0)
    return channels


def _eye_face_frames() -> tuple[FaceFrame, ...]:
    channels = seed_channel_matrices()
    frames = []
    for name in FACE_NAMES:
        rows = channels[name]
        right, forward, up = (np.round(PERFORMER_TO_EYE @ row, 12) for row in rows)
        frames.append(FaceFrame(name, forward + 0.0, up + 0.0, right + 0.0))
    return tuple(frames)


_EYE_FRAMES = _eye_face_frames()


def face_frames(eye_to_world=None) -> tuple[FaceFrame, ...]:
    """The six capture orientations, in the seed's order.

    Parameters
    ----------
    eye_to_world : (3, 3) float, optional
        Rotation whose columns are the eye frame's x, y, z axes in world
        coordinates (the transpose of the view matrix's rotation part).
        Omitted, the frames are returned in eye coordinates.

    Returns
    -------
    tuple of FaceFrame
        Front looks at the viewer (+z eye), back looks where the viewer looks.
    """
    if eye_to_world is None:
        return _EYE_FRAMES
    rotation = np.asarray(eye_to_world, dtype=float)
    if rotation.shape != (3, 3):
        raise ValueError(f"eye_to_world must be a (3, 3) rotation, got shape {rotation.shape}")
    return tuple(
        FaceFrame(f.name, rotation @ f.forward, rotation @ f.up, rotation @ f.right)
        for f in _EYE_FRAMES
    )


def eye_to_world_from_view_matrix(view_matrix: ArrayLike) -> np.ndarray:
    """Rotation from eye to world coordinates.

    Parameters
    ----------
    view_matrix : (4, 4) float
        World-to-eye matrix (VTK's ``GetViewTransformMatrix``).

    Returns
    -------
    (3, 3) float
        Orthonormal rotation; columns are the eye axes in world coordinates.
    """
    view_matrix = np.asarray(view_matrix, dtype=float)
    rotation = view_matrix[:3, :3]
    # Drop any scale a user matrix may have put in the camera transform.
    u, _, vt = np.linalg.svd(rotation)
    return (u @ vt).T


def fov_scale(face_size: int, margin_texels: float = 1.0) -> float:
    """Widening of a face's field of view that leaves a filter margin.

    The seed's seam fix: each face is rendered with a slightly wider field of
    view and the disc's texture coordinates only reach the 90-degree part,
    so bilinear filtering never weights in a neighbouring face's texels.

    Parameters
    ----------
    face_size : int
        Face edge in texels.
    margin_texels : float, default: 1.0
        Texels kept outside the 90-degree square on every side.

    Returns
    -------
    float
        ``tan(fov / 2)`` of the widened face, >= 1.
    """
    if face_size <= 2 * margin_texels:
        raise ValueError(f"face_size {face_size} leaves no room for a {margin_texels}-texel margin")
    return face_size / (face_size - 2.0 * margin_texels)


def view_angle_degrees(scale: float) -> float:
    """Full field of view (degrees) for a face widened by ``scale``."""
    return float(np.degrees(2.0 * np.arctan(scale)))


def face_half_angle(scale: float) -> float:
    """Half-angle (radians) of the narrowest cone about a face's axis that holds its frustum.

    A face widened by ``scale`` reaches ``scale`` along both image axes, so its corners,
    the directions furthest from the axis, lie at ``atan(scale * sqrt(2))``.

    >>> from pvenvmap.geometry.cube import face_half_angle
    >>> round(float(np.degrees(face_half_angle(1.0))), 2)
    54.74
    """
    return float(np.arctan(scale * np.sqrt(2.0)))


def bounding_spheres(bounds: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """The spheres through the corners of boxes.

    Parameters
    ----------
    bounds : (n, 6) float
        VTK bounds: ``xmin, xmax, ymin, ymax, zmin, zmax`` of each box.

    Returns
    -------
    centres : (n, 3) float
    radii : (n,) float

    Examples
    --------
    >>> from pvenvmap.geometry.cube import bounding_spheres
    >>> bounding_spheres([[0, 2, 0, 2, 0, 2]])
    (array([[1., 1., 1.]]), array([1.73205081]))
    """
    boxes = np.asarray(bounds, dtype=float).reshape(-1, 6)
    centres = 0.5 * (boxes[:, 0::2] + boxes[:, 1::2])
    with np.errstate(invalid="ignore", over="ignore"):
        radii = 0.5 * np.linalg.norm(boxes[:, 1::2] - boxes[:, 0::2], axis=1)
    return centres, radii


def cone_meets_spheres(
    apex: ArrayLike, axis: ArrayLike, half_angle: float, centres: ArrayLike, radii: ArrayLike
) -> np.ndarray:
    """Whether each sphere reaches into a cone (its apex at ``apex``, opening along ``axis``).

    Conservative: a sphere that holds the apex, or one that is not finite, meets it.

    Parameters
    ----------
    apex : (3,) float
    axis : (3,) float
        Any length but zero.
    half_angle : float
        Radians, up to pi.
    centres : (n, 3) float
    radii : (n,) float

    Returns
    -------
    (n,) bool

    Examples
    --------
    >>> from pvenvmap.geometry.cube import cone_meets_spheres
    >>> centres = [[0, 0, -5], [0, 0, 5], [2, 0, -3], [4, 0, -3]]
    >>> cone_meets_spheres((0, 0, 0), (0, 0, -1), 0.5, centres, [1, 1, 1, 1])
    array([ True, False,  True, False])
    """
    offsets = np.asarray(centres, dtype=float) - np.asarray(apex, dtype=float)
    radii = np.asarray(radii, dtype=float)
    axis = np.asarray(axis, dtype=float)
    distance = np.sqrt(np.einsum("ij,ij->i", offsets, offsets))
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        cosine = (offsets @ axis) / (distance * np.sqrt(axis @ axis))
        angle = np.arccos(np.clip(cosine, -1.0, 1.0))
        widening = np.arcsin(np.clip(radii / distance, 0.0, 1.0))
        meets = angle <= half_angle + widening
    unknown = ~(np.isfinite(distance) & np.isfinite(radii) & np.isfinite(cosine))
    return meets | (distance <= radii) | unknown


def faces_meet_boxes(
    apex: ArrayLike, frames: Sequence[FaceFrame], scale: float, bounds: ArrayLike
) -> np.ndarray:
    """Whether each box can show in each face: it is not wholly outside one of the planes
    that bound the face's view (its four sides, ``scale`` wide, and the plane through
    ``apex`` across its axis).

    Conservative: a box may pass and still fall outside the view near a corner, and a box
    that is not finite passes.

    Parameters
    ----------
    apex : (3,) float
        The face cameras' position.
    frames : sequence of FaceFrame
    scale : float
        ``tan`` of the faces' half field of view (:func:`fov_scale`).
    bounds : (n, 6) float
        VTK bounds: ``xmin, xmax, ymin, ymax, zmin, zmax`` of each box.

    Returns
    -------
    (len(frames), n) bool

    Examples
    --------
    >>> from pvenvmap.geometry.cube import face_frames, faces_meet_boxes
    >>> front, left = face_frames()[:2]  # looking along +z and +x
    >>> faces_meet_boxes((0, 0, 0), [front, left], 1.0, [[-1, 1, -1, 1, 4, 5]])
    array([[ True],
           [False]])
    """
    boxes = np.asarray(bounds, dtype=float).reshape(-1, 6)
    points = boxes[:, _BOX_CORNERS] - np.asarray(apex, dtype=float)  # (n, 8, 3)
    # each corner along each face's axis, right and up: (n, 8, faces)
    axes = [np.array([getattr(f, name) for f in frames]).T for name in ("forward", "right", "up")]
    with np.errstate(invalid="ignore", over="ignore"):
        ahead, across, up = (points @ a for a in axes)
        reach = scale * ahead
        outside = (
            np.all(ahead < 0.0, axis=1)
            | np.all(across > reach, axis=1)
            | np.all(-across > reach, axis=1)
            | np.all(up > reach, axis=1)
            | np.all(-up > reach, axis=1)
        )
    return (~outside | ~np.all(np.isfinite(boxes), axis=1)[:, None]).T


_BOX_CORNERS = np.stack(np.meshgrid([0, 1], [2, 3], [4, 5], indexing="ij"), axis=-1).reshape(-1, 3)
"""Indices into VTK bounds of a box's eight corners."""


def face_coordinates(directions: ArrayLike, frame: FaceFrame) -> np.ndarray:
    """Project directions onto a face's image plane.

    Parameters
    ----------
    directions : (n, 3) float
        Directions in the same frame as ``frame``; need not be unit length.
    frame : FaceFrame

    Returns
    -------
    (n, 2) float
        ``(a, b)``: image coordinates where the 90-degree square is [-1, 1].
    """
    d = np.atleast_2d(np.asarray(directions, dtype=float))
    depth = d @ frame.forward
    return np.column_stack([(d @ frame.right) / depth, (d @ frame.up) / depth])


def face_of_direction(
    directions: ArrayLike, frames: Sequence[FaceFrame] | None = None
) -> np.ndarray:
    """Index of the face each direction falls on.

    Parameters
    ----------
    directions : (n, 3) float
    frames : tuple of FaceFrame, optional
        Defaults to the eye-space frames.

    Returns
    -------
    (n,) int
    """
    frames = _EYE_FRAMES if frames is None else frames
    d = np.atleast_2d(np.asarray(directions, dtype=float))
    forwards = np.array([f.forward for f in frames])
    return np.argmax(d @ forwards.T, axis=1)


def atlas_coordinates(face_index: ArrayLike, face_ab, scale: float = 1.0) -> np.ndarray:
    """Texture coordinates into the 2x3 atlas.

    Parameters
    ----------
    face_index : (n,) int
        Slot of each point (see :data:`FACE_NAMES`): column ``i % 3``, row
        ``i // 3``, row 0 at the bottom (OpenGL's texture origin).
    face_ab : (n, 2) float
        Face image coordinates from :func:`face_coordinates`.
    scale : float, default: 1.0
        ``tan(fov / 2)`` the faces were rendered with (:func:`fov_scale`).

    Returns
    -------
    (n, 2) float
        ``(u, v)`` in [0, 1].
    """
    index = np.asarray(face_index)
    ab = np.atleast_2d(np.asarray(face_ab, dtype=float))
    local = 0.5 + 0.5 * ab / scale
    column = index % ATLAS_COLUMNS
    row = index // ATLAS_COLUMNS
    return np.column_stack(
        [(column + local[:, 0]) / ATLAS_COLUMNS, (row + local[:, 1]) / ATLAS_ROWS]
    )


def direction_to_atlas(
    directions: ArrayLike, scale: float = 1.0, frames: Sequence[FaceFrame] | None = None
) -> np.ndarray:
    """Cube-map lookup: atlas texture coordinates of each direction.

    Parameters
    ----------
    directions : (n, 3) float
        In the frame of ``frames`` (eye frame by default).
    scale : float, default: 1.0
    frames : tuple of FaceFrame, optional

    Returns
    -------
    (n, 2) float
    """
    frames = _EYE_FRAMES if frames is None else frames
    d = np.atleast_2d(np.asarray(directions, dtype=float))
    faces = face_of_direction(d, frames)
    ab = np.empty((len(d), 2))
    for i, frame in enumerate(frames):
        mask = faces == i
        if mask.any():
            ab[mask] = face_coordinates(d[mask], frame)
    return atlas_coordinates(faces, ab, scale)


def atlas_to_direction(
    uv: ArrayLike, scale: float = 1.0, frames: Sequence[FaceFrame] | None = None
) -> np.ndarray:
    """Inverse of :func:`direction_to_atlas` (unit directions).

    Parameters
    ----------
    uv : (n, 2) float
    scale : float, default: 1.0
    frames : tuple of FaceFrame, optional

    Returns
    -------
    (n, 3) float
    """
    frames = _EYE_FRAMES if frames is None else frames
    uv = np.atleast_2d(np.asarray(uv, dtype=float))
    cx = uv[:, 0] * ATLAS_COLUMNS
    cy = uv[:, 1] * ATLAS_ROWS
    column = np.clip(np.floor(cx), 0, ATLAS_COLUMNS - 1).astype(int)
    row = np.clip(np.floor(cy), 0, ATLAS_ROWS - 1).astype(int)
    a = (2.0 * (cx - column) - 1.0) * scale
    b = (2.0 * (cy - row) - 1.0) * scale
    index = row * ATLAS_COLUMNS + column
    forward = np.array([f.forward for f in frames])[index]
    right = np.array([f.right for f in frames])[index]
    up = np.array([f.up for f in frames])[index]
    d = forward + a[:, None] * right + b[:, None] * up
    return d / np.linalg.norm(d, axis=1, keepdims=True)

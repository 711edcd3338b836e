"""The warnings pvenvmap gives where a reflection is known to be wrong.

:class:`ReflectionAccuracyWarning` is raised once per cause and reflector:
an object near the reflector (no parallax), the camera inside the
reflector, a concave reflector (it would see itself).  :class:`SceneChecks`
decides when each check must run again; the geometry behind them is pure
numpy, in :mod:`pvenvmap.geometry.shape`.
"""

from __future__ import annotations

import contextlib
import sys
import warnings
from typing import TYPE_CHECKING

import numpy as np

from .geometry import shape
from .render import actor_data

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


if TYPE_CHECKING:
    from collections.abc import Sequence

    from vtkmodules.vtkCommonDataModel import vtkDataSet
    from vtkmodules.vtkRenderingCore import vtkActor, vtkProp3D, vtkRenderer


class ReflectionAccuracyWarning(UserWarning):
    """A reflection is drawn, but the scene is one where the method is known to err.

    Examples
    --------
    Silence it for one block (the benchmarks measure these scenes on purpose):

    >>> import warnings
    >>> import pvenvmap
    >>> with warnings.catch_warnings():
    ...     warnings.filterwarnings("ignore", category=pvenvmap.ReflectionAccuracyWarning)
    """


class ClientSideRenderingWarning(UserWarning):
    """The plotter is shown by a renderer that cannot run pvenvmap's shaders.

    Jupyter's client-side backends (PyVista's ``"client"`` and ``"html"``)
    draw with vtk.js in the browser, which does not run VTK's shader
    replacements: reflective meshes would show their plain colour.  Use the
    ``"static"`` backend or trame's server-side rendering (``"trame"``,
    ``"server"``).
    """


CLIENT_SIDE_BACKENDS = ("client", "html")
"""PyVista Jupyter backends that render in the browser with vtk.js."""


def warn_if_client_side(backend: str | None) -> None:
    """Warn with :class:`ClientSideRenderingWarning` if ``backend`` renders with vtk.js."""
    if backend in CLIENT_SIDE_BACKENDS:
        warnings.warn(
            f"the {backend!r} Jupyter backend renders with vtk.js, which does not run VTK's "
            "shader replacements: dynamic reflections will show as plain surfaces. Use "
            "pv.set_jupyter_backend('static') or trame's server-side 'trame'/'server'",
            ClientSideRenderingWarning,
            stacklevel=user_stacklevel(),
        )


def user_stacklevel() -> int:
    """``stacklevel`` for ``warnings.warn`` that names the caller's own line.

    Counts the frames above the caller that belong to pvenvmap or pyvista
    (a warning raised while rendering would otherwise point inside them).
    """
    level, frame = 1, sys._getframe(1)
    while frame is not None and frame.f_globals.get("__name__", "").split(".")[0] in (
        "pvenvmap",
        "pyvista",
    ):
        frame, level = frame.f_back, level + 1
    return level


@contextlib.contextmanager
def quiet_accuracy_warnings():
    """Silence :class:`ReflectionAccuracyWarning` (the benchmarks measure the
    failing regimes on purpose)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ReflectionAccuracyWarning)
        yield


class SceneChecks:
    """The accuracy checks of one reflector, each warning once per cause.

    Parameters
    ----------
    renderer : vtkRenderer
    actor : vtkActor
        The reflector.
    """

    def __init__(self, renderer: vtkRenderer, actor: vtkActor) -> None:
        self.renderer = renderer
        self.actor = actor
        self.warned: set[str] = set()
        self.solved: frozenset[str] = frozenset()
        """Warning causes the reflection's method gets right (``Method.exact_for``)."""
        self.self_seen = 0.0
        self.closed = True  # whether the last shape check found the surface closed
        self.winding: shape.WindingSample | None = None
        """Which way the faces wind, where the last shape check found them closed and
        wound consistently (:mod:`pvenvmap.render.face_culling` culls by it)."""
        self.centre_enclosed = False  # and the centre of its bounds shut in by it
        self._shape = ShapeCheck()
        self._shape_checks = 0  # full shape checks run: what the caster below was built for
        self._caster: tuple | None = None  # (the shape check it was built at, the caster)
        self._shut_in: dict[int, tuple] = {}  # id(prop) -> (what it was judged for, verdict)

    def outside(self, props: Sequence[vtkProp3D]) -> list:
        """``props`` but those the reflector's surface shuts in (:meth:`shuts_in`).  Every
        prop of every frame passes here: the reflector's bounds and the camera are read
        once, and a prop that is not within those bounds costs one ``GetBounds``."""
        if not self.centre_enclosed:
            return list(props)
        x0, x1, y0, y1, z0, z1 = self.actor.GetBounds()
        cx, cy, cz = self.renderer.GetActiveCamera().GetPosition()
        if x0 <= cx <= x1 and y0 <= cy <= y1 and z0 <= cz <= z1:
            return list(props)  # from inside, what the mirror holds shows in it
        kept = []
        for prop in props:
            b = prop.GetBounds()
            within = (
                b is not None
                and x0 <= b[0] <= b[1] <= x1
                and y0 <= b[2] <= b[3] <= y1
                and z0 <= b[4] <= b[5] <= z1
            )
            if not (within and self._encloses(prop, b)):
                kept.append(prop)
        return kept

    def shuts_in(self, prop: vtkProp3D) -> bool:
        """Whether the reflector's surface shuts ``prop`` in, out of reach of every mirror
        ray from its outside: the reflector's own centre enclosed (its last shape check),
        the prop's bounds inside the reflector's, its centre enclosed too
        (:func:`~pvenvmap.render.actor_data.encloses`), and the camera outside the
        reflector's bounds (from inside, the prop shows in the mirror)."""
        return not self.outside([prop])

    def _encloses(self, prop: vtkProp3D, bounds) -> bool:
        """Whether the reflector's surface encloses the centre of ``bounds`` (``prop``'s),
        judged again when the prop changes or a full shape check runs; the ray caster is
        built once per full shape check, and only for a prop within the bounds."""
        key = (self._shape_checks, actor_data.change_key(prop), tuple(bounds))
        judged = self._shut_in.get(id(prop))
        if judged is None or judged[0] != key:
            if self._caster is None or self._caster[0] != self._shape_checks:
                surface = actor_data.world_surface(self.actor)
                self._caster = (self._shape_checks, actor_data.ray_caster(surface))
            centre = 0.5 * (np.asarray(bounds[0::2], float) + np.asarray(bounds[1::2], float))
            judged = (key, actor_data.encloses(self._caster[1], centre))
            self._shut_in[id(prop)] = judged
        return judged[1]

    def check_scene(self, props: Sequence[vtkProp3D], centroid: np.ndarray, radius: float) -> None:
        """Warn where the scene around the reflector defeats an environment map (unless the
        reflection's method gets it right: :attr:`solved`)."""
        near = shape.NEAR_RATIO * radius
        ratio = np.inf
        for prop in props:
            if shape.bounds_distance(centroid, prop.GetBounds()) >= near:
                continue
            ratio = min(ratio, actor_data.surface_distance(prop, centroid) / radius)
        if ratio < shape.NEAR_RATIO:
            self.warn_once(
                "near",
                f"an object is {ratio:.2f} reflector radii from the reflector's centroid: an "
                "environment map shows it without parallax, so its reflection is misplaced "
                "(see docs/accuracy.md, 'objects near the reflector')",
            )
        camera = np.asarray(self.renderer.GetActiveCamera().GetPosition())
        if np.linalg.norm(camera - centroid) < radius:
            self.warn_once(
                "camera",
                "the camera is inside the reflector's bounding sphere: the reflection of a "
                "surface seen from inside is not meaningful",
            )

    def check_shape_if_changed(self, data: vtkDataSet, *, warn: bool = True) -> None:
        """Run :meth:`check_shape` if the reflector's shape changed enough to matter."""
        if "concave" in self.warned or data is None or data.GetNumberOfPoints() == 0:
            return
        if self._shape.needs_full_check(data):
            self.check_shape(warn=warn)
            self._shape.record(data, closed=self.closed)

    def shape_current(self, data: vtkDataSet) -> bool:
        """Whether the last shape check saw ``data``'s topology (a deformation keeps it)."""
        return self._shape.saw_topology(data)

    @property
    def concave(self) -> bool:
        """Whether the last shape check found the reflector seeing itself."""
        return self.self_seen > shape.CONCAVE_FRACTION

    def check_shape(self, *, warn: bool = True) -> None:
        """Measure how much the reflector sees itself; warn if it is concave (and ``warn``)."""
        self._shape_checks += 1
        surface = actor_data.world_surface(self.actor, triangulate=False)
        # Cast about the reflector's own centre: far from the origin, world
        # coordinates leave too few digits for the rays' start offset.
        centre = np.asarray(surface.center)
        surface.points = surface.points - centre
        faces = surface.regular_faces
        oriented = shape.is_closed_and_oriented(faces, surface.n_points)
        self.closed = oriented or shape.is_closed(faces)
        normals = surface.point_data["Normals"]
        convex = self.closed and shape.seen_convex(surface.points, normals)
        self.winding = None
        if oriented:
            self.winding = shape.WindingSample(surface.points, faces, convex=convex)
        if convex:
            # A closed convex surface never sees itself and holds its centre: no rays
            # to cast, and no locator to build for them (0.12 s for a million triangles).
            self.self_seen = 0.0
            self.centre_enclosed = True
        else:
            cast = actor_data.ray_caster(surface)
            self.self_seen = shape.self_visibility(
                surface.points, normals, closed=self.closed, cast=cast
            )
            # one locator for both: the concave method's self layer needs the centre outside
            self.centre_enclosed = actor_data.encloses(cast, np.zeros(3))
        if warn:
            self.warn_shape()

    def warn_shape(self) -> None:
        """Warn, once, if the last shape check found the reflector concave."""
        if self.concave:
            self.warn_once(
                "concave",
                f"the reflector is concave ({self.self_seen:.0%} of sampled mirror rays hit it "
                "again): an environment map cannot show its self-reflections",
            )

    def warn_once(self, cause: str, message: str) -> None:
        """Warn with :class:`ReflectionAccuracyWarning` unless ``cause`` has been, or the
        method solves it."""
        if cause not in self.warned and cause not in self.solved:
            self.warned.add(cause)
            warnings.warn(message, ReflectionAccuracyWarning, stacklevel=user_stacklevel())


class ShapeCheck:
    """When the concavity check must run again, at a cost independent of the mesh.

    The full check casts rays against the whole surface.  A change of the
    surface's topology runs it again; a change of its points alone (a
    deformation) first scores a fixed sample of vertices and their normals
    with :func:`pvenvmap.geometry.shape.tangent_plane_score`, and repeats the
    full check only if the surface has folded markedly further than when it
    was last checked.
    """

    GROWTH = 1.5
    """Score growth over the last full check's that calls for another."""

    FLOOR = 1e-3
    """Scores below this (of the sample's extent) count as convex."""

    def __init__(self) -> None:
        self._topology = None
        self._data_mtime = -1
        self._closed = True
        self._sample = np.zeros(0, dtype=int)
        self._score = 0.0

    @staticmethod
    def _topology_key(data: vtkDataSet):
        # By content, not MTime: a pipeline (PyVista's smooth shading) builds
        # new cell arrays on every update even when only the points moved.
        # A fixed sample of the connectivity keeps the key's cost constant.
        from vtkmodules.util.numpy_support import vtk_to_numpy

        key = [data.GetClassName(), data.GetNumberOfPoints(), data.GetNumberOfCells()]
        if data.IsA("vtkPolyData"):
            for cells in (data.GetPolys(), data.GetStrips()):
                ids = vtk_to_numpy(cells.GetConnectivityArray())
                key.append((len(ids), ids[shape.even_sample(len(ids), 64)].tobytes()))
        else:
            key.append(data.GetMTime())
        return tuple(key)

    def saw_topology(self, data: vtkDataSet) -> bool:
        """Whether the last full check was of ``data``'s topology."""
        return self._topology is not None and self._topology_key(data) == self._topology

    def needs_full_check(self, data: vtkDataSet) -> bool:
        if data.GetMTime() == self._data_mtime:
            return False
        if self._topology_key(data) != self._topology:
            return True
        score = self._sample_score(data)
        if score is None:
            return True
        self._data_mtime = data.GetMTime()
        return score > max(self.GROWTH * self._score, self.FLOOR)

    def record(self, data: vtkDataSet, *, closed: bool) -> None:
        """Remember the shape a full check has just judged (``closed``: whether it found the
        surface closed)."""
        self._topology = self._topology_key(data)
        self._data_mtime = data.GetMTime()
        n = data.GetNumberOfPoints()
        self._sample = shape.even_sample(n, 200)
        self._closed = closed
        self._score = self._sample_score(data) or 0.0

    def _sample_score(self, data: vtkDataSet) -> float | None:
        points, normals = _sampled_points_and_normals(data, self._sample)
        if normals is None:
            return None
        return shape.tangent_plane_score(points, normals, closed=self._closed)


def _sampled_points_and_normals(data: vtkDataSet, sample: ArrayLike):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    normals = data.GetPointData().GetNormals()
    if normals is None or data.GetPoints() is None:
        return None, None
    points = vtk_to_numpy(data.GetPoints().GetData())
    return points[sample].astype(float), vtk_to_numpy(normals)[sample].astype(float)

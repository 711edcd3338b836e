"""``method="auto"``: the cheapest method that is right for this reflector in this scene.

The rule, from the speed/accuracy chart measured against the true mirror
(docs/accuracy.md, "Choosing a method"):

1. a flat reflector gets ``planar``: exact, one render of the scene;
2. a reflector with objects within :data:`FAR_RATIO` of its radius, or a
   concave one, gets ``localized``: an environment map alone misplaces what
   is near by the parallax between the capture point and the surface;
3. otherwise (everything far: parallax under about a face texel) the seed's
   ``spheremap``, the cheapest of the environment maps on the chart's front.

:class:`~pvenvmap.DynamicReflection` decides again when the reflector's
shape or the scene around it changes.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from ..geometry import mirror, shape
from ..render.actor_data import mapper_input, world_points

if TYPE_CHECKING:
    from collections.abc import Sequence

    from vtkmodules.vtkRenderingCore import vtkActor, vtkProp3D

AUTO = "auto"
"""The ``method=`` value that asks for a choice."""

FAR_RATIO = 64.0
"""Objects farther than this many reflector radii show with a parallax under
about one texel of 128-px faces (``1 / FAR_RATIO`` radians)."""


ROUGH_ENOUGH = 0.5
"""PBR roughness from which near objects need no search: against the glossy truth the cube
map is as close as ``localized`` (near scene, 0.5: 18.9 dB against 18.2) at half the cost
(``benchmarks/glossy_chart.py``, docs/materials.md); at 0.2 the search still gains 2 dB."""


class Choice(NamedTuple):
    """A method chosen for a reflector, and why."""

    name: str
    reason: str


FLAT_SAMPLE = 4096
"""Points of a large reflector whose plane is fitted first (:func:`reflector_is_flat`)."""

SAMPLE_FAR_FROM_FLAT = 1e-2
"""A sample that leaves its plane by this fraction of its extent (a thousand times
:data:`~pvenvmap.geometry.mirror.FLAT_TOLERANCE`) shows the reflector is not flat: a
least-squares plane and a sample's extent cannot account for so much."""


def reflector_is_flat(actor: vtkActor) -> bool:
    """:func:`is_flat` for the reflector's world points, decided on :data:`FLAT_SAMPLE` of
    them when they are far from flat (a deforming million-point sphere: a plane fitted to
    every point on every frame cost 40 ms)."""
    data = mapper_input(actor)
    if data is None or data.GetNumberOfPoints() <= FLAT_SAMPLE:
        return is_flat(world_points(actor))
    sample = world_points(actor, at_most=FLAT_SAMPLE)
    try:
        if mirror.fit_plane(sample)[2] > SAMPLE_FAR_FROM_FLAT:
            return False
    except ValueError:
        pass  # a degenerate sample decides nothing
    return is_flat(world_points(actor))


def is_flat(points: np.ndarray) -> bool:
    """Whether world points lie on one plane (:data:`pvenvmap.geometry.mirror.FLAT_TOLERANCE`)."""
    if len(points) < 3:
        return False
    try:
        return mirror.fit_plane(points)[2] <= mirror.FLAT_TOLERANCE
    except ValueError:
        return False


def choose(
    actor: vtkActor,
    *,
    props: Sequence[vtkProp3D],
    nearest_ratio: float,
    concave: bool,
    glossy: bool = False,
    roughness: float = 0.0,
    enclosed: bool = False,
) -> Choice:
    """The method for ``actor``.

    Parameters
    ----------
    actor : vtkActor
        The reflector.
    props : sequence of vtkProp3D
        The rest of the scene.
    nearest_ratio : float
        The nearest object's distance from the reflector's centre, in
        reflector radii (``inf`` when there is none).
    concave : bool
        Whether the reflector sees itself.
    enclosed : bool, default: False
        Whether its surface shuts its centre in (then no layer of itself can be captured
        there, and its self-reflections are not drawn: the reason says so).
    glossy : bool, default: False
        Whether its PBR material is rough (:mod:`pvenvmap.render.material`): ``planar``
        blurs only what its mirrored view holds, so a rough flat reflector is
        ``localized`` (near objects in place, and blurred over the whole lobe).
    roughness : float, default: 0.0
        Its PBR roughness: from :data:`ROUGH_ENOUGH` the blur hides the parallax an
        environment map misses, and near objects get the cube map.

    Returns
    -------
    Choice
    """
    if reflector_is_flat(actor):
        if glossy:
            return Choice(
                "localized",
                "the reflector is flat and rough: the distance-corrected map, blurred by its "
                "roughness (a planar mirror blurs only what its mirrored view holds)",
            )
        return Choice("planar", "the reflector is flat: a planar mirror is exact")
    if concave:
        reason = "the reflector is concave: the distance-corrected map follows each ray"
        if enclosed:
            reason += (
                " (its surface shuts its centre in, where its own layer would hold the inside "
                "of its walls: its self-reflections are not drawn)"
            )
        return Choice("localized", reason)
    if nearest_ratio < FAR_RATIO and glossy and roughness >= ROUGH_ENOUGH:
        return Choice(
            "cubemap",
            f"an object is {nearest_ratio:.3g} reflector radii away, but the reflector is "
            f"rough (roughness {roughness:.2g}): its blur hides the parallax an environment "
            "map misses",
        )
    if nearest_ratio < FAR_RATIO:
        return Choice(
            "localized",
            f"an object is {nearest_ratio:.3g} reflector radii away: an environment map "
            "alone would misplace it",
        )
    return Choice(
        "spheremap",
        f"everything is at least {FAR_RATIO:g} reflector radii away (parallax under a "
        "texel): the seed's sphere map",
    )


def nearest_ratio(props: Sequence[vtkProp3D], centroid: np.ndarray, radius: float) -> float:
    """The nearest prop's bounding-box distance from ``centroid``, in units of ``radius``."""
    if radius <= 0:
        return np.inf
    distances = [shape.bounds_distance(centroid, p.GetBounds()) for p in props]
    return float(min(distances, default=np.inf)) / radius

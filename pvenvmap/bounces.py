"""Maps that show another reflector's map out of date, and when to make them again.

A capture draws the other reflectors with the maps they hold while it runs: of two
mirrors that see each other, the one captured first draws the other before that one
has any map (its map is the background colour then), and nothing in its own scene
changes when the other's arrives.  A reflection whose capture saw an older map of
another captures again, once, when that other's map is newer.  A capture made for that
reason alone is one bounce beyond the newest map it follows, and none is made beyond
:data:`MAX_BOUNCES`: two mirrors would otherwise remake each other on every frame.

A capture's faces draw the others with their lookups turned to each face's camera
(:class:`OtherLookups`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .geometry import cube

if TYPE_CHECKING:
    from collections.abc import Iterable, Sequence

    import numpy as np

MAX_BOUNCES = 1
"""Recaptures made only because another reflector's map changed, in a row."""


def seen_maps(others: Iterable) -> dict[int, int]:
    """What a capture now draws of the other reflections: each one's count of complete
    maps, by identity."""
    return {id(o): o.captures for o in others}


def bounce_due(seen: dict[int, int], others: Iterable) -> int | None:
    """The bounce a recapture would be if another reflection completed a map since
    ``seen`` (:func:`seen_maps` at the last capture) was taken, or None: nothing newer,
    or past :data:`MAX_BOUNCES`."""
    newer = [o.bounce for o in others if seen.get(id(o), o.captures) != o.captures]
    if not newer:
        return None
    bounce = 1 + max(newer)
    return bounce if bounce <= MAX_BOUNCES else None


class OtherLookups:
    """The other reflections a capture draws, turned to each of its cameras: a
    :class:`~pvenvmap.methods.base.CaptureJob`'s ``before_view``.

    Parameters
    ----------
    others : sequence of DynamicReflection
        Where they stand is read now, once for all the capture's cameras.
    """

    def __init__(self, others: Sequence) -> None:
        self.others = list(others)
        self._spheres = cube.bounding_spheres([o.actor.GetBounds() for o in self.others])

    def __call__(
        self, eye_to_world: np.ndarray, eye_position: np.ndarray, half_angle: float | None = None
    ) -> None:
        others = self.others
        if half_angle is not None:
            # Only those the camera's cone reaches (sixteen mirrors: 2,900 lookups turned
            # in a first frame, 70-80 ms; about a quarter of them reach into each face).
            seen = cube.cone_meets_spheres(
                eye_position, -eye_to_world[:, 2], half_angle, *self._spheres
            )
            others = [other for other, shown in zip(others, seen, strict=True) if shown]
        for other in others:
            other.method.before_other_view()
            other.face_view(eye_to_world, parallel=False, eye_position=eye_position)

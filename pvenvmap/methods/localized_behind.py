"""What the objects near a ``localized`` reflector hide: its background and shell layers.

A ray that passes behind an object near the reflector is hidden from the capture point:
the main layer holds the object's near side there.  Two more layers, at a quarter of the
faces' edge, answer for it: the scene without the near objects (the background layer:
what they hide), and the depths of their far sides (the shell layer: a ray in front of a
shell is inside its object), drawn by the near objects themselves with their front faces
culled (:func:`~pvenvmap.render.face_culling.front_faces_culled`).
:class:`LayersBehindNearObjects` captures them for
:class:`~pvenvmap.methods.localized.LocalizedMethod`; the search that reads them is
``pvenvmapTraceBack`` in :mod:`pvenvmap.methods.localized_glsl`.
"""

from __future__ import annotations

from contextlib import nullcontext
from typing import TYPE_CHECKING

import numpy as np

from ..geometry.shape import bounds_distance
from ..geometry.sizing import clipping_range
from ..render import surface_shader
from ..render.actor_data import change_key, redraw_key, surface_distance
from ..render.cube_capture import CubeCapture
from ..render.depth_maps import DepthMap
from ..render.face_culling import front_faces_culled
from ..render.framebuffers import RenderTarget
from ..render.proxies import ProxyCache
from .localized_glsl import BACK_NONE, BACK_OBJECTS, BACK_SKY

if TYPE_CHECKING:
    from .base import CaptureJob


BACK_RATIO = 4.0
"""Objects nearer than this many reflector radii (surface distance) are left out of the
background layer, which holds what they hide from the capture point; their far sides
(front faces culled) make the shell layer's depths."""

BACK_DIVISOR = 4
"""The background and shell layers' faces are this many times coarser than the main faces."""


class LayersBehindNearObjects:
    """The background and shell layers of a reflector's captures (a mixin of
    :class:`~pvenvmap.methods.localized.LocalizedMethod`, whose window, options, radius,
    face frames and field of view they use)."""

    def _init_layers_behind(self) -> None:
        # The scene without the objects near the reflector, coarser: what they hide.
        self.back_capture = CubeCapture(self.window)
        self.back_map = RenderTarget(self.window)  # trades storage with its capture's atlas
        self.back_distance = DepthMap(self.window)
        self.shell_capture = CubeCapture(self.window)
        self.shell_distance = DepthMap(self.window)
        self.back_layer = BACK_NONE
        self._back_proxies = ProxyCache()  # the background drawn at its own, coarser detail
        self._distances: dict[int, tuple] = {}  # id(prop) -> (prop, change key, distance)
        # "back"/"shell" -> (what it shows, what its depths show), as keys
        self._layer_keys: dict[str, tuple] = {}

    def _capture_background(self, job: CaptureJob) -> None:
        """What the objects near the reflector hide: the background and shell layers.

        The background layer is the scene without the near objects; the shell layer holds
        the depths of their far sides (front faces culled, as the centre sees them).  A ray
        that passes behind a near object is inside it while it is in front of its shell,
        and meets what the background layer holds once it is beyond.
        """
        near = BACK_RATIO * self._radius
        far, shells = [], []
        for prop in job.props:
            close = bounds_distance(job.centroid, prop.GetBounds()) < near and (
                self._surface_distance(prop, job.centroid) < near
            )
            if not close:
                far.append(prop)
            elif prop.IsA("vtkActor"):
                shells.append(prop)
        present = {id(prop) for prop in job.props}
        self._distances = {k: v for k, v in self._distances.items() if k in present}
        if len(far) == len(job.props):
            self.back_layer = BACK_NONE
            return
        # A skybox (the backdrop's, or the user's) lies at infinity and leaves no depth:
        # behind the near objects there is then nothing to search, only the sky to look up.
        at_finite_distance = [prop for prop in far if not prop.IsA("vtkSkybox")]
        self.back_layer = BACK_OBJECTS if at_finite_distance else BACK_SKY
        # The main faces' field of view, so that one direction-to-texel mapping serves all.
        scale = self.capture_scale(job.face_size)
        size = max(job.face_size // BACK_DIVISOR, 16)
        if self.options.decimate:
            far = self._back_proxies.select(far, job.centroid, size)
        # (name, props, capture, depths, the target its colours are shown from or None
        # where only its depths are used (then a recapture for the lights alone has
        # nothing to draw), before each face)
        layers = (
            ("back", far, self.back_capture, self.back_distance, self.back_map, job.before_view),
            # depths only: no other reflector's lookup to turn to the face cameras
            ("shell", shells, self.shell_capture, self.shell_distance, None, None),
        )
        for name, props, capture, depths, shown, before_face in layers:
            depths_only = shown is None
            if not props:
                # Nothing to draw: no depths, and a capture renderer's background is one
                # colour (what lies behind the objects comes as props: the backdrop's
                # skybox), so the background layer is that colour in every direction,
                # one texel of it, which the search's lookups all read.
                depths.show_nothing()
                if shown is not None:
                    shown.ensure_size(1, 1)
                    shown.clear(job.background)
                self._layer_keys.pop(name, None)
                continue
            # What the layer's depths depend on: the scene's geometry (the job's key)
            # and which props it draws, at its size.  Colours no light changes (a
            # skybox, unlit props) are kept as the depths are, keyed by what they show.
            key = depth = None
            kept_whole = depths_only or _unlit(props)
            if job.geometry_key is not None:
                key = depth = (job.geometry_key, tuple(p.__this__ for p in props), size, scale)
                if not depths_only:
                    key = (*depth, tuple(job.background), tuple(redraw_key(p) for p in props))
            kept = self._layer_keys.get(name)
            if kept_whole and key is not None and kept is not None and kept[0] == key:
                continue  # the same picture: nothing to draw
            clip = clipping_range(job.centroid, [p.GetBounds() for p in props], scale=scale)
            # the shell: the near objects' far sides, as the centre outside them sees them
            culled = front_faces_culled(props, self.window) if depths_only else nullcontext()
            with culled:
                capture.capture(
                    props=props,
                    lights=job.lights,
                    background=job.background,
                    centroid=job.centroid,
                    frames=self.frames(job.map_frame),
                    face_size=size,
                    scale=scale,
                    clip=clip,
                    before_face=before_face,
                    environment=job.environment,
                )
            held = capture.atlas
            if shown is not None:
                shown.ensure_size(*held.size)
                held.exchange(shown)  # the colours and depths shown, without a copy
                held = shown
            depths.show(held, *clip)
            self._layer_keys[name] = (key, depth)

    def _surface_distance(self, prop, centroid: np.ndarray) -> float:
        """:func:`surface_distance`, kept while the prop, its data and the centroid stay."""
        key = (*change_key(prop), tuple(centroid))
        entry = self._distances.get(id(prop))
        if entry is None or entry[0] is not prop or entry[1] != key:
            entry = (prop, key, surface_distance(prop, centroid))
            self._distances[id(prop)] = entry
        return entry[2]


def _unlit(props) -> bool:
    """Whether no light changes what ``props`` show: none, or skyboxes (their texture alone,
    whatever their property says) and unlit actors only, none of them another reflector
    (whose picture changes with its own map)."""
    return all(
        p.IsA("vtkSkybox")
        or (
            p.IsA("vtkActor")
            and not p.GetProperty().GetLighting()
            and p.GetProperty().GetTexture(surface_shader.TEXTURE_NAME) is None
        )
        for p in props
    )

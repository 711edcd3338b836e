"""PyVista integration: the ``reflections`` component and ``dynamic_reflection=``.

``import pvenvmap`` registers a plotter component, ``plotter.reflections``
(PyVista's own extension point, with a close hook), and wraps
``BasePlotter.add_mesh`` once so that it accepts ``dynamic_reflection``.
The wrapper only parses the option and hands the new actor to the
component; everything else is PyVista's own ``add_mesh``.
"""

from __future__ import annotations

import functools
import inspect
import warnings
from typing import Any

import pyvista as pv
from pyvista.plotting.plotter import BasePlotter

from . import diagnostics
from .options import ReflectionOptions, parse_options
from .reflector import DynamicReflection
from .vtkutil import eye_to_world

_PATCH_MARK = "__pvenvmap_original__"

_PARAMETER_DOC = """\
        dynamic_reflection : bool | dict | pvenvmap.ReflectionOptions, default: False
            Added by :mod:`pvenvmap`.  Give the mesh a live mirror reflection
            of the rest of the scene, captured from its centroid and updated
            as the camera, the mesh or the scene changes.  ``True`` uses the
            defaults; a dict sets :class:`pvenvmap.ReflectionOptions` fields,
            for example ``{"method": "cubemap", "resolution": 256}``.
            Reachable afterwards through ``plotter.reflections``.

"""


@pv.register_plotter_component("reflections")
class Reflections:
    """The dynamic reflections of one plotter (``plotter.reflections``).

    Parameters
    ----------
    plotter : pyvista.Plotter

    Examples
    --------
    >>> import pyvista as pv
    >>> import pvenvmap
    >>> pl = pv.Plotter(off_screen=True)
    >>> _ = pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    >>> actor = pl.add_mesh(pv.Sphere(), dynamic_reflection=True)
    >>> len(pl.reflections)
    1
    >>> pl.reflections[actor].options.method
    'spheremap'
    >>> pl.close()
    """

    def __init__(self, plotter) -> None:
        self._plotter = plotter
        self._items: dict[int, DynamicReflection] = {}
        self._observers: dict[int, tuple[Any, int]] = {}

    def add(
        self, actor, options: Any = True, *, renderer=None, implementation=DynamicReflection
    ) -> DynamicReflection:
        """Give ``actor`` a dynamic reflection.

        Parameters
        ----------
        actor : pyvista.Actor
            An actor already in ``renderer``.
        options : bool | dict | ReflectionOptions, default: True
        renderer : pyvista.Renderer, optional
            Defaults to the plotter's active renderer.
        implementation : type, default: DynamicReflection
            The class that does the work; the benchmark passes its
            CPU-readback baseline here.

        Returns
        -------
        DynamicReflection
        """
        parsed = parse_options(options)
        if parsed is None:
            raise ValueError("Reflections.add needs options that enable a reflection, got False")
        renderer = self._plotter.renderer if renderer is None else renderer
        if not renderer.HasViewProp(actor):
            raise ValueError("the actor must be added to the renderer before it can reflect")
        self.remove(actor)
        reflection = implementation(renderer, actor, parsed)
        self._items[id(actor)] = reflection
        key = id(renderer)
        if key not in self._observers:
            tag = renderer.AddObserver("StartEvent", functools.partial(self._on_render, renderer))
            self._observers[key] = (renderer, tag)
        return reflection

    def remove(self, actor) -> None:
        """Stop reflecting on ``actor`` and release what it made."""
        reflection = self._items.pop(id(actor), None)
        if reflection is not None:
            reflection.release()
        self._drop_idle_observers()

    def request_update(self) -> None:
        """Recapture every reflection on the next render (``update="manual"``)."""
        for reflection in self:
            reflection.request_update()

    def _prune(self) -> None:
        for key, reflection in list(self._items.items()):
            if not reflection.renderer.HasViewProp(reflection.actor):
                del self._items[key]
                reflection.release()
        self._drop_idle_observers()

    def _drop_idle_observers(self) -> None:
        used = {id(r.renderer) for r in self._items.values()}
        for key in list(self._observers):
            if key not in used:
                renderer, tag = self._observers.pop(key)
                renderer.RemoveObserver(tag)

    def _on_render(self, renderer, _obj=None, _event=None) -> None:
        self._prune()
        mine = [r for r in self._items.values() if r.renderer is renderer]
        for reflection in list(mine):
            try:
                reflection.on_render(mine)
            except Exception as error:
                # An exception escaping a VTK observer aborts the interpreter;
                # drop this reflection instead and say why, loudly.
                self.remove(reflection.actor)
                mine.remove(reflection)
                warnings.warn(
                    f"dynamic reflection disabled on an actor after an error: {error!r}",
                    RuntimeWarning,
                    stacklevel=diagnostics.user_stacklevel(),
                )
        if len(mine) > 1:
            # A capture turned the others' lookups to its face cameras; turn
            # them back to the main camera for the frame itself.
            view = eye_to_world(renderer)
            for reflection in mine:
                reflection.face_view(view)

    def __getitem__(self, actor) -> DynamicReflection:
        self._prune()
        return self._items[id(actor)]

    def __contains__(self, actor) -> bool:
        self._prune()
        return id(actor) in self._items

    def __iter__(self):
        self._prune()
        return iter(list(self._items.values()))

    def __len__(self) -> int:
        self._prune()
        return len(self._items)

    def __plotter_close__(self) -> None:
        for reflection in self._items.values():
            reflection.release()
        self._items.clear()
        self._drop_idle_observers()

    __plotter_deep_clean__ = __plotter_close__


def _patched_signature(original) -> inspect.Signature:
    signature = inspect.signature(original)
    params = list(signature.parameters.values())
    new = inspect.Parameter(
        "dynamic_reflection",
        inspect.Parameter.KEYWORD_ONLY,
        default=False,
        annotation="bool | dict | ReflectionOptions",
    )
    at = next(
        (i for i, p in enumerate(params) if p.kind is inspect.Parameter.VAR_KEYWORD), len(params)
    )
    return signature.replace(parameters=[*params[:at], new, *params[at:]])


def _patched_doc(doc: str | None) -> str | None:
    if not doc:
        return doc
    marker = "        **kwargs : dict, optional"
    if marker in doc:
        return doc.replace(marker, _PARAMETER_DOC + marker, 1)
    return doc + "\n" + _PARAMETER_DOC


def enable() -> None:
    """Make ``add_mesh`` accept ``dynamic_reflection`` (idempotent)."""
    current = BasePlotter.add_mesh
    if getattr(current, _PATCH_MARK, None) is not None:
        return
    original = current

    @functools.wraps(original)
    def add_mesh(self, *args, dynamic_reflection: Any = False, **kwargs):
        options = parse_options(dynamic_reflection)
        if options is not None and "smooth_shading" not in kwargs:
            # A mirror needs interpolated normals; flat facets break the image.
            kwargs["smooth_shading"] = True
        actor = original(self, *args, **kwargs)
        if options is not None:
            self.reflections.add(actor, options, renderer=self.renderer)
        return actor

    add_mesh.__signature__ = _patched_signature(original)
    add_mesh.__doc__ = _patched_doc(original.__doc__)
    setattr(add_mesh, _PATCH_MARK, original)
    BasePlotter.add_mesh = add_mesh


def disable() -> None:
    """Restore PyVista's own ``add_mesh``."""
    original = getattr(BasePlotter.add_mesh, _PATCH_MARK, None)
    if original is not None:
        BasePlotter.add_mesh = original


__all__ = ["ReflectionOptions", "Reflections", "disable", "enable"]

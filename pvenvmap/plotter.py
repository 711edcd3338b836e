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
import weakref
from typing import TYPE_CHECKING, Any

import pyvista as pv
from pyvista.plotting.plotter import BasePlotter
from pyvista.plotting.renderer import Renderer

from . import budget, diagnostics, interaction
from .options import ReflectionOptions, parse_options
from .reflector import DynamicReflection
from .render.actor_data import drop_frame_keys, eye_to_world, surface_problem

if TYPE_CHECKING:
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer


_PATCH_MARK = "__pvenvmap_original__"

# Every plotter's reflections, so that removing an actor through PyVista
# releases its reflection at once rather than at the next render.
_REGISTRIES: weakref.WeakSet = weakref.WeakSet()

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
    >>> pl.reflections[actor].options.method, pl.reflections[actor].method.name
    ('auto', 'localized')
    >>> pl.close()
    """

    def __init__(self, plotter: pv.Plotter) -> None:
        self._plotter = plotter
        self._items: dict[int, DynamicReflection] = {}
        self._observers: dict[int, tuple[Any, int]] = {}
        self._faults: dict[int, str] = {}
        # Reflectors taken out with remove_actor, held weakly with their options: the same
        # actor added back (a Qt app toggling it) is a mirror again.
        self._dormant: dict[int, tuple[weakref.ref, ReflectionOptions]] = {}
        self._interactive_faces: int | None = budget.DEFAULT_INTERACTIVE_FACES
        _REGISTRIES.add(self)

    @property
    def interactive_faces(self) -> int | None:
        """Faces all of the plotter's reflections may capture together in one interactive
        frame (a mouse drag under way), the largest reflectors on screen that changed
        first; a map whose update does not fit shows its last complete map until it does,
        and the first still frame after the interaction captures the rest.  ``None``: no
        limit; ``0``: no capture until the interaction ends.  Default
        :data:`pvenvmap.budget.DEFAULT_INTERACTIVE_FACES` (:mod:`pvenvmap.budget`).

        Examples
        --------
        >>> import pyvista as pv
        >>> import pvenvmap
        >>> pl = pv.Plotter(off_screen=True)
        >>> pl.reflections.interactive_faces
        2
        >>> pl.reflections.interactive_faces = 6  # one whole map per interactive frame
        >>> pl.close()
        """
        return self._interactive_faces

    @interactive_faces.setter
    def interactive_faces(self, value: int | None) -> None:
        self._interactive_faces = budget.check_faces(value)

    def add(
        self, actor: vtkActor, options: Any = True, *, renderer: vtkRenderer | None = None
    ) -> DynamicReflection:
        """Give ``actor`` a dynamic reflection.

        Parameters
        ----------
        actor : pyvista.Actor
            An actor already in ``renderer``, drawing one surface mesh.
        options : bool | dict | ReflectionOptions, default: True
        renderer : pyvista.Renderer, optional
            Defaults to the plotter's active renderer.

        Returns
        -------
        DynamicReflection

        Raises
        ------
        TypeError, ValueError
            Bad options, or an actor that cannot be a mirror (see
            docs/reliability.md); the actor is then left as it was.
        """
        parsed = parse_options(options)
        if parsed is None:
            raise ValueError("Reflections.add needs options that enable a reflection, got False")
        renderer = self._plotter.renderer if renderer is None else renderer
        if not renderer.HasViewProp(actor):
            raise ValueError("the actor must be added to the renderer before it can reflect")
        self._prune()
        self.remove(actor)  # and its dormant entry
        reflection = DynamicReflection(renderer, actor, parsed)
        self._items[id(actor)] = reflection
        key = id(renderer)
        if key not in self._observers:
            tag = renderer.AddObserver("StartEvent", functools.partial(self._on_render, renderer))
            self._observers[key] = (renderer, tag)
        return reflection

    def remove(self, actor: vtkActor) -> None:
        """Stop reflecting on ``actor`` and release what it made.

        Unlike ``plotter.remove_actor``, after which the same actor added back reflects
        again, this ends its reflection for good.
        """
        self._dormant.pop(id(actor), None)
        reflection = self._items.pop(id(actor), None)
        self._faults.pop(id(actor), None)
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
                self._faults.pop(key, None)
                self._dormant[key] = (weakref.ref(reflection.actor), reflection.options)
                reflection.release()
        for key, (actor, _options) in list(self._dormant.items()):
            if actor() is None:
                del self._dormant[key]
        self._drop_idle_observers()

    def _revive(self, actor: vtkActor, renderer: vtkRenderer) -> None:
        """Reflect again on an actor that ``remove_actor`` took out, now added back."""
        entry = self._dormant.get(id(actor))
        if entry is None or entry[0]() is not actor:
            return
        if not any(r is renderer for r in self._plotter.renderers):
            return
        try:
            self.add(actor, entry[1], renderer=renderer)
        except (TypeError, ValueError) as error:
            # it changed into something that cannot mirror while it was out
            self._dormant.pop(id(actor), None)
            warnings.warn(
                f"{_actor_name(actor)} was added back without its reflection: {error}",
                RuntimeWarning,
                stacklevel=diagnostics.user_stacklevel(),
            )

    def _drop_idle_observers(self) -> None:
        used = {id(r.renderer) for r in self._items.values()}
        for key in list(self._observers):
            if key not in used:
                renderer, tag = self._observers.pop(key)
                renderer.RemoveObserver(tag)

    def _on_render(self, renderer: vtkRenderer, _obj=None, _event=None) -> None:
        self._prune()
        mine = [r for r in self._items.values() if r.renderer is renderer]
        failed: dict[int, str] = {}
        for reflection in mine:
            reflection.prepare()
        if len(mine) > 1:  # another's capture may draw it before its own turn
            for reflection in mine:
                _guarded(failed, reflection, reflection.update_shading)
        prop_keys: dict = {}  # the frame's key of each prop, made once for all reflections
        frame_budget = budget.FaceBudget(None)
        if interaction.interactive(renderer.GetRenderWindow()):
            frame_budget = budget.FaceBudget(self._interactive_faces)
            order = budget.serving_order(
                [r.screen_diameter() for r in mine], [r.frames_waited for r in mine]
            )
            mine = [mine[i] for i in order]
        for reflection in mine:
            _guarded(
                failed,
                reflection,
                lambda r=reflection: r.on_render(mine, prop_keys=prop_keys, budget=frame_budget),
            )
            # It may have changed itself (a method switch): those after it read it anew,
            # as those before it read it as it was, which is what each read without sharing.
            drop_frame_keys(prop_keys, reflection.actor)
        if len(mine) > 1:
            # A capture turned the others' lookups to its face cameras; turn
            # them back to the main camera for the frame itself.
            view = eye_to_world(renderer)
            for reflection in mine:
                reflection.face_view(view)
        # A capture this frame drew the reflectors with face cameras: none is still.
        still = not any(r.captured_this_frame for r in mine)
        for reflection in mine:
            if id(reflection.actor) not in failed:
                _guarded(failed, reflection, lambda r=reflection: r.before_main_view(still=still))
        for reflection in mine:
            key = id(reflection.actor)
            if key not in failed:
                self._faults.pop(key, None)
                continue
            # Said once per cause; the last map stays on screen and later frames retry:
            # the cause (an emptied mesh, a removed light) may go away.
            if self._faults.get(key) != failed[key]:
                warnings.warn(
                    f"the dynamic reflection on {_actor_name(reflection.actor)} could not be "
                    f"updated ({failed[key]}); it shows its last map and retries every frame",
                    RuntimeWarning,
                    stacklevel=diagnostics.user_stacklevel(),
                )
            self._faults[key] = failed[key]

    @property
    def faults(self) -> dict:
        """The reflections whose last update failed: ``{actor name: message}``."""
        names = {id(r.actor): _actor_name(r.actor) for r in self._items.values()}
        return {names[k]: message for k, message in self._faults.items() if k in names}

    def __getitem__(self, actor: vtkActor) -> DynamicReflection:
        self._prune()
        return self._items[id(actor)]

    def __contains__(self, actor: vtkActor) -> bool:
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
        self._dormant.clear()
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


def _guarded(failed: dict, reflection: DynamicReflection, step) -> None:
    """Run one step of a reflection's frame; record its error in ``failed`` by actor.

    An exception escaping a VTK observer aborts the interpreter.  Only the message is kept:
    the exception's traceback would keep the plotter's frames alive.
    """
    try:
        step()
    except Exception as error:
        failed[id(reflection.actor)] = f"{type(error).__name__}: {error}"


def _actor_name(actor: vtkActor) -> str:
    name = getattr(actor, "name", None)
    return f"actor {name!r}" if name else f"actor {actor.GetClassName()} at {hex(id(actor))}"


SPLIT_EDGES_UP_TO = 100_000
"""Cells up to which ``dynamic_reflection`` splits sharp edges by default.

Averaged across a sharp edge, point normals bend the reflection in the band of facets
beside it; with more cells than this the band is a facet or two of a fine mesh, while
splitting (``vtkPolyDataNormals``) costs about 0.45 s for a million triangles, again
on every frame a deforming mesh changes.
"""


def _cell_count(mesh: Any) -> int:
    """Cells of what ``add_mesh`` was given: 0 where it cannot tell (an algorithm)."""
    if hasattr(mesh, "IsA") and mesh.IsA("vtkDataSet"):
        return int(mesh.GetNumberOfCells())
    return 0


def check_mesh(mesh: Any) -> None:
    """Refuse, before anything is added, a mesh that cannot be a mirror.

    Parameters
    ----------
    mesh : Any
        What was passed to ``add_mesh``.  Algorithms and other inputs that
        only show their data once their pipeline runs are checked after
        ``add_mesh`` instead.

    Raises
    ------
    TypeError
        A ``MultiBlock``.
    ValueError
        A data set with cells, none of them a surface (points, lines).
    """
    if isinstance(mesh, pv.MultiBlock) or (
        hasattr(mesh, "IsA") and mesh.IsA("vtkCompositeDataSet")
    ):
        raise TypeError(
            "dynamic_reflection needs a single mesh, not a MultiBlock: combine its blocks "
            "first (mesh.combine().extract_surface(algorithm='dataset_surface'))"
        )
    if hasattr(mesh, "IsA") and mesh.IsA("vtkDataSet"):
        data = mesh
    elif isinstance(mesh, (list, tuple)) or hasattr(mesh, "__array__"):
        data = pv.wrap(mesh) if not isinstance(mesh, (list, tuple)) else None
    else:
        return
    problem = surface_problem(data) if data is not None else None
    if problem is not None:
        raise ValueError(f"dynamic_reflection: {problem}")


def enable() -> None:
    """Make ``add_mesh`` accept ``dynamic_reflection`` (idempotent)."""
    current = BasePlotter.add_mesh
    if getattr(current, _PATCH_MARK, None) is not None:
        return
    original = current

    @functools.wraps(original)
    def add_mesh(self, *args, dynamic_reflection: Any = False, **kwargs):
        options = parse_options(dynamic_reflection)
        if options is None:
            return original(self, *args, **kwargs)
        mesh = args[0] if args else kwargs.get("mesh")
        check_mesh(mesh)
        if "smooth_shading" not in kwargs and "split_sharp_edges" not in kwargs:
            # A mirror needs interpolated normals (flat facets break the
            # image), but averaged across a sharp edge they bend a flat
            # face's reflection: split there, where facets are large enough
            # for the bend to show (docs/reliability.md).
            kwargs["smooth_shading"] = True
            kwargs["split_sharp_edges"] = _cell_count(mesh) <= SPLIT_EDGES_UP_TO
        state = _PlotterState(self)
        actor = original(self, *args, **kwargs)
        try:
            self.reflections.add(actor, options, renderer=self.renderer)
        except Exception:
            state.restore(actor)
            raise
        if getattr(self, "notebook", False):  # Qt plotters have no notebook mode
            diagnostics.warn_if_client_side(pv.global_theme.jupyter_backend)
        return actor

    add_mesh.__signature__ = _patched_signature(original)
    add_mesh.__doc__ = _patched_doc(original.__doc__)
    setattr(add_mesh, _PATCH_MARK, original)
    BasePlotter.add_mesh = add_mesh

    remove_actor = Renderer.remove_actor

    @functools.wraps(remove_actor)
    def remove_actor_and_reflection(self, *args, **kwargs):
        removed = remove_actor(self, *args, **kwargs)
        for registry in list(_REGISTRIES):
            if registry._items:
                registry._prune()
        return removed

    setattr(remove_actor_and_reflection, _PATCH_MARK, remove_actor)
    Renderer.remove_actor = remove_actor_and_reflection

    add_actor = Renderer.add_actor

    @functools.wraps(add_actor)
    def add_actor_and_reflection(self, actor, *args, **kwargs):
        added = add_actor(self, actor, *args, **kwargs)
        for registry in list(_REGISTRIES):
            if registry._dormant:
                registry._revive(actor, self)
        return added

    setattr(add_actor_and_reflection, _PATCH_MARK, add_actor)
    Renderer.add_actor = add_actor_and_reflection

    show = pv.Plotter.show

    @functools.wraps(show)
    def show_and_check_backend(self, *args, **kwargs):
        backend = kwargs.get("jupyter_backend")
        if backend is not None and len(self.reflections):
            diagnostics.warn_if_client_side(backend)
        return show(self, *args, **kwargs)

    setattr(show_and_check_backend, _PATCH_MARK, show)
    pv.Plotter.show = show_and_check_backend


class _PlotterState:
    """What ``add_mesh`` changes besides adding the actor, to undo a refused one."""

    def __init__(self, plotter: pv.Plotter) -> None:
        self.plotter = plotter
        self.renderer = plotter.renderer
        self.camera_set = self.renderer.camera_set
        self.camera = self.renderer.camera.copy()
        self.bars = set(plotter.scalar_bars.keys())

    def restore(self, actor: vtkActor) -> None:
        self.renderer.remove_actor(actor, reset_camera=False, render=False)
        for title in set(self.plotter.scalar_bars.keys()) - self.bars:
            self.plotter.remove_scalar_bar(title, render=False)
        self.renderer.camera = self.camera
        self.renderer.camera_set = self.camera_set


def disable() -> None:
    """Restore PyVista's own ``add_mesh``."""
    original = getattr(BasePlotter.add_mesh, _PATCH_MARK, None)
    if original is not None:
        BasePlotter.add_mesh = original
    original = getattr(Renderer.remove_actor, _PATCH_MARK, None)
    if original is not None:
        Renderer.remove_actor = original
    original = getattr(Renderer.add_actor, _PATCH_MARK, None)
    if original is not None:
        Renderer.add_actor = original
    original = getattr(pv.Plotter.show, _PATCH_MARK, None)
    if original is not None:
        pv.Plotter.show = original


__all__ = ["ReflectionOptions", "Reflections", "disable", "enable"]

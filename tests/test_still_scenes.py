"""Props that VTK touches while it draws them, beside a mirror: nothing changed, no map made.

A map is made again when what the captures show changed, as the props' keys
(``actor_data.redraw_key``) say.  Some props change their times while VTK draws them and
show the same: these must not make every frame, or the frame after their first, a capture.
"""

from __future__ import annotations

import pytest
import pyvista as pv
import vtk

import pvenvmap  # noqa: F401


def _vtk_actor(actor_class):
    """A cube drawn by a bare ``vtkPolyDataMapper``, which has no lookup table until its
    first draw makes the default one."""

    def add(pl):
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputData(pv.Cube(center=(2.5, 0, 0)))
        actor = actor_class()
        actor.SetMapper(mapper)
        pl.add_actor(actor)
        return actor

    return add


def _assembly(pl):
    # every draw of an assembly pokes each part's matrix and puts it back
    part = pv.Actor(mapper=pv.DataSetMapper(pv.Cube(center=(2.5, 0, 0))))
    assembly = vtk.vtkAssembly()
    assembly.AddPart(part)
    pl.add_actor(assembly)
    return part


def _clip_plane_widget(pl):
    pl.add_mesh_clip_plane(pv.Cube(center=(2.5, 0, 0)), show_scalar_bar=False)


PROPS = {
    "raw VTK actor": _vtk_actor(vtk.vtkActor),
    "vtkLODActor": _vtk_actor(vtk.vtkLODActor),
    "vtkAssembly": _assembly,
    "add_mesh_clip_plane": _clip_plane_widget,
}


def _captures_over_still_frames(add_prop, method, frames=4):
    pl = pv.Plotter(off_screen=True, window_size=(120, 90))
    try:
        prop = add_prop(pl)
        actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": method})
        reflection = pl.reflections[actor]
        captures = []
        for _ in range(frames):
            pl.render()
            pl.screenshot()
            captures.append(reflection.captures)
        return pl, prop, reflection, captures
    except BaseException:
        pl.close()
        raise


@pytest.mark.parametrize("method", ["cubemap", "localized"])
@pytest.mark.parametrize("name", list(PROPS))
def test_props_that_vtk_touches_while_drawing_make_no_map_again(name, method):
    """Captures over four still frames were [1, 2, 2, 2] (a raw VTK actor, a LOD actor, a
    clip-plane widget: a default lookup table made at the first draw) and [1, 2, 3, 4]
    (an assembly, which touches its parts every draw)."""
    pl, _, _, captures = _captures_over_still_frames(PROPS[name], method)
    pl.close()
    assert captures == [1, 1, 1, 1]


def test_an_assemblys_part_moved_still_makes_the_map_again():
    pl, part, reflection, captures = _captures_over_still_frames(_assembly, "cubemap")
    try:
        part.position = (0.0, 1.0, 0.0)
        pl.render()
        assert reflection.captures == captures[-1] + 1
    finally:
        pl.close()


def test_a_silhouette_beside_a_mirror_is_not_remade_every_frame():
    """After every capture pvenvmap marked the window's cameras modified (so that VTK sends
    the main view's lights again), and a silhouette, which depends on the camera, was remade
    on the next frame, and with it the map: a capture every frame ([1, 2, 3, 4]).  The
    renderers' light collections are marked instead.  (The frame after the first still
    makes one: the silhouette is remade once at the first draw, as VTK sets the clipping
    range.)"""

    def silhouette(pl):
        pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), silhouette=True)

    pl, _, _, captures = _captures_over_still_frames(silhouette, "cubemap", frames=6)
    pl.close()
    assert captures[-1] == captures[2] <= 2, captures

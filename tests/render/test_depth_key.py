"""What a capture's depths key on: the geometry drawn, not its colours."""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv
import vtk

from pvenvmap.render import actor_data, shape_keys


def _actor():
    pl = pv.Plotter(off_screen=True)
    mesh = pv.Sphere()
    mesh["height"] = mesh.points[:, 2].copy()
    actor = pl.add_mesh(mesh, scalars="height", show_scalar_bar=False)
    return pl, mesh, actor


COLOURS_ALONE = {
    "colour": lambda pl, mesh, actor: setattr(actor.prop, "color", "red"),
    "lighting": lambda pl, mesh, actor: setattr(actor.prop, "specular", 0.8),
    "scalars hidden": lambda pl, mesh, actor: setattr(actor.mapper, "scalar_visibility", False),
    "colour map": lambda pl, mesh, actor: actor.mapper.lookup_table.SetHueRange(0.3, 0.9),
    "scalar range": lambda pl, mesh, actor: actor.mapper.SetScalarRange(-2, 2),
}

GEOMETRY = {
    "points moved": lambda pl, mesh, actor: mesh.points.__setitem__(slice(None), mesh.points * 2),
    "placement": lambda pl, mesh, actor: setattr(actor, "position", (1.0, 0.0, 0.0)),
    "hidden": lambda pl, mesh, actor: actor.SetVisibility(False),
    "wires": lambda pl, mesh, actor: setattr(actor.prop, "style", "wireframe"),
    "translucent": lambda pl, mesh, actor: setattr(actor.prop, "opacity", 0.5),
    "culled": lambda pl, mesh, actor: setattr(actor.prop, "culling", "back"),
    "point size": lambda pl, mesh, actor: setattr(actor.prop, "point_size", 9.0),
    "clipped": lambda pl, mesh, actor: actor.mapper.AddClippingPlane(vtk.vtkPlane()),
    "new cells": lambda pl, mesh, actor: mesh.copy_from(pv.Sphere(theta_resolution=9)),
    "cells edited": lambda pl, mesh, actor: _edit_cells(mesh),
    "raw points, then Modified()": lambda pl, mesh, actor: _edit_raw_points(mesh),
    "ghost cells": lambda pl, mesh, actor: mesh.cell_data.set_array(
        np.r_[np.full(10, 32, np.uint8), np.zeros(mesh.n_cells - 10, np.uint8)], "vtkGhostType"
    ),
}


def _edit_raw_points(mesh):
    # VTK's idiom: the array edited behind its back, the data set marked modified
    from vtkmodules.util.numpy_support import vtk_to_numpy

    vtk_to_numpy(mesh.GetPoints().GetData())[:] *= 1.5
    mesh.Modified()


def _edit_cells(mesh):
    # in place, as an index array edit does: a cell array's own time does not follow it
    from vtkmodules.util.numpy_support import vtk_to_numpy

    connectivity = mesh.GetPolys().GetConnectivityArray()
    ids = vtk_to_numpy(connectivity)
    ids[[0, 1]] = ids[[1, 0]]
    connectivity.Modified()


@pytest.mark.parametrize("change", COLOURS_ALONE)
def test_a_change_of_colours_alone_keeps_the_depth_key(change):
    pl, mesh, actor = _actor()
    pl.screenshot()
    depth, redraw = shape_keys.depth_key(actor), actor_data.redraw_key(actor)
    COLOURS_ALONE[change](pl, mesh, actor)
    assert actor_data.redraw_key(actor) != redraw, "a capture draws it again"
    assert shape_keys.depth_key(actor) == depth
    pl.close()


@pytest.mark.parametrize("change", GEOMETRY)
def test_a_change_of_what_is_drawn_changes_the_depth_key(change):
    pl, mesh, actor = _actor()
    pl.screenshot()
    depth = shape_keys.depth_key(actor)
    GEOMETRY[change](pl, mesh, actor)
    assert shape_keys.depth_key(actor) != depth
    pl.close()


def test_props_other_than_polygon_data_key_as_they_redraw():
    pl = pv.Plotter(off_screen=True)
    volume = pl.add_volume(pv.ImageData(dimensions=(4, 4, 4)).elevation(), show_scalar_bar=False)
    grid = pl.add_mesh(pv.ImageData(dimensions=(3, 3, 3)))
    pl.screenshot()
    for prop in (volume, grid):
        assert shape_keys.depth_key(prop) == actor_data.redraw_key(prop)
    assert np.isfinite(pl.screenshot()).all()
    pl.close()


def test_the_geometry_caches_key_on_shape_and_normals_not_on_colours():
    """``change_key`` (surface distances, the reflector's rays and its self
    layer) follows the points, normals and cells, not the colours' arrays of the data the
    mapper draws."""
    pl, _, actor = _actor()
    pl.screenshot()  # its pipeline run: change_key reads the mapper's input as it is
    key = actor_data.change_key(actor)
    drawn = actor.mapper.dataset
    drawn.cell_data["id"] = np.arange(drawn.n_cells)
    assert actor_data.change_key(actor) == key
    normals = drawn.GetPointData().GetNormals()
    normals.SetTuple3(0, 0.0, 0.0, 1.0)
    normals.Modified()
    assert actor_data.change_key(actor) != key
    pl.close()


def test_a_props_primitive_width_is_what_it_draws_wider_than_its_bounds(make_plotter):
    """Points and lines span pixels round their positions in any view (the search's boxes
    are padded by half of it, geometry.sizing.captured_boxes); a surface alone spans none."""
    pl = make_plotter()
    surface = pl.add_mesh(pv.Sphere(), point_size=9, line_width=4)
    edged = pl.add_mesh(pv.Sphere(), show_edges=True, line_width=4, point_size=9)
    wires = pl.add_mesh(pv.Sphere(), style="wireframe", line_width=3)
    points = pl.add_points(np.zeros((3, 3)), point_size=20, render_points_as_spheres=True)
    lines = pl.add_mesh(pv.Line(), line_width=5)
    assembly = vtk.vtkAssembly()
    assembly.AddPart(points)
    widths = [actor_data.primitive_width(p) for p in (surface, edged, wires, points, lines)]
    assert widths == [0.0, 4.0, 3.0, 20.0, 5.0]
    assert actor_data.primitive_width(assembly) == 20.0
    # turned to whichever camera draws it: no box of its bounds holds it in every face
    follower = vtk.vtkFollower()
    follower.SetMapper(surface.GetMapper())
    follower.SetCamera(pl.camera)
    assert actor_data.primitive_width(follower) == np.inf

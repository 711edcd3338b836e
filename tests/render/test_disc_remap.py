"""The disc pass (stage 2) on its own."""

from __future__ import annotations

import numpy as np

from pvenvmap.tools import scenes


def test_disc_program_draws_what_vtks_polydata_shader_draws(room, frame):
    """The disc pass's minimal program changes the cost, not one pixel."""
    pl, reflector = room(resolution=64, method="spheremap")
    pl.camera_position = scenes.ROOM_CAMERAS[1]
    frame(pl)
    remap = pl.reflections[reflector].method.remap
    size = remap.target.size[0]
    minimal = remap.target.read_rgb()
    shader = remap.actor.GetShaderProperty()
    shader.SetVertexShaderCode(None)  # back to VTK's template
    shader.SetFragmentShaderCode(None)
    remap.render(size, pl.renderer.GetBackground())
    vtk_default = remap.target.read_rgb()
    pl.close()
    assert minimal.std() > 20  # the walls, not a blank map
    np.testing.assert_array_equal(minimal, vtk_default)

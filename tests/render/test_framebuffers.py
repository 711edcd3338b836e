"""Render targets on their own: trading storage, clearing a rectangle."""

from __future__ import annotations

import numpy as np
import pytest

from pvenvmap.render import framebuffers
from pvenvmap.render.framebuffers import RenderTarget, clear_bound, saved_framebuffers


def _filled(window, rgb, *, depth=True, size=(8, 4)):
    target = RenderTarget(window, depth=depth)
    target.ensure_size(*size)
    target.clear(rgb)
    return target


def test_trading_storage_swaps_what_each_texture_shows(make_plotter):
    pl = make_plotter()
    pl.show(auto_close=False)
    window = pl.render_window
    red, blue = _filled(window, (1, 0, 0)), _filled(window, (0, 0, 1))
    red_texture = red.texture
    red.exchange(blue)
    assert red.texture is red_texture  # what shaders were handed stays theirs
    assert red.texture.GetTextureObject() is red.fbo.GetColorAttachmentAsTextureObject(0)
    np.testing.assert_array_equal(red.read_rgb()[0, 0], (0, 0, 255))
    np.testing.assert_array_equal(blue.read_rgb()[0, 0], (255, 0, 0))
    for target in (red, blue):
        target.release()


@pytest.mark.parametrize(("depth", "size"), [(False, (8, 4)), (True, (4, 4))])
def test_only_targets_alike_trade_storage(make_plotter, depth, size):
    pl = make_plotter()
    pl.show(auto_close=False)
    window = pl.render_window
    a, b = _filled(window, (1, 0, 0)), _filled(window, (0, 0, 1), depth=depth, size=size)
    with pytest.raises(ValueError, match="same size and formats"):
        a.exchange(b)
    np.testing.assert_array_equal(a.read_rgb()[0, 0], (255, 0, 0))  # nothing traded
    for target in (a, b):
        target.release()


def test_a_bound_target_is_cleared_whole_whatever_the_scissor(make_plotter):
    pl = make_plotter()
    pl.show(auto_close=False)
    window = pl.render_window
    target = _filled(window, (1, 1, 1))
    state = window.GetState()
    with saved_framebuffers(window):
        target.bind_for_drawing()
        state.Push()
        state.vtkglEnable(framebuffers.GL_SCISSOR_TEST)
        state.vtkglScissor(2, 1, 3, 2)  # a VTK renderer's viewport left in the state
        clear_bound(window, (0.0, 0.0, 1.0))
        state.Pop()
    image = target.read_rgb()
    assert (image == (0, 0, 255)).all()
    target.release()

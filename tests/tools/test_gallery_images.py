"""Image regression (pytest-pyvista) for the gallery's scenes, beside their geometric checks.

Each test builds the scene a gallery example draws, in its quick mode, and ``show()`` compares
the picture with ``tests/tools/image_cache/`` (PyVista's image error, pytest-pyvista's default
thresholds).  After an intended change: ``python -m pytest tests/tools/test_gallery_images.py
--reset_image_cache``, look at the new images, commit them.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest
import pyvista as pv

EXAMPLES = Path(__file__).parents[2] / "examples"


def example(name: str):
    """The example's module, imported from its file (``examples/`` is not a package)."""
    spec = importlib.util.spec_from_file_location(f"gallery_{name}", EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


@pytest.fixture(autouse=True)
def _environment(monkeypatch):
    monkeypatch.setattr(pv, "OFF_SCREEN", True)


def test_seed_stages(verify_image_cache):
    pl, _ = example("seed_stages").build(quick=True)
    pl.show()


def test_reflective_scene(verify_image_cache):
    pl, _ = example("reflective_scene").build(quick=True)
    pl.show()


def test_scientific_isosurface(verify_image_cache):
    pl = example("scientific_isosurface").build(quick=True, plain=False)
    pl.show()


def test_load_mesh(verify_image_cache):
    pl = example("load_mesh").build(pv.examples.examples.nutfile, quick=True)
    pl.show()


def test_animation_first_frame(verify_image_cache):
    module = example("animation")
    pl = pv.Plotter(off_screen=True, window_size=(320, 240))
    module.scene(pl)
    pl.camera_position = module.CAMERA
    pl.show()

"""Sphinx configuration: the pvenvmap docs site (``sphinx-build -W docs docs/_build/html``)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
os.environ.setdefault("PYVISTA_OFF_SCREEN", "true")

import pyvista as pv
from pyvista.plotting.utilities.sphinx_gallery import Scraper

import pvenvmap

# Plotters stay listed after close() so that the scraper can save their last image:
# the reflection is made server side, so the gallery shows static images, not vtk.js scenes.
pv.BUILDING_GALLERY = True
pv.OFF_SCREEN = True

project = "pvenvmap"
author = "the pvenvmap developers"
copyright = "2026, the pvenvmap developers"
release = version = pvenvmap.__version__

extensions = [
    "myst_parser",
    "numpydoc",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx_gallery.gen_gallery",
]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
exclude_patterns = ["_build", "data", "Thumbs.db", ".DS_Store"]
myst_heading_anchors = 3
myst_enable_extensions = ["dollarmath"]
suppress_warnings = ["config.cache"]  # the gallery's callables are not picklable

autosummary_generate = True
templates_path = ["_templates"]
autodoc_typehints = "none"  # numpydoc's Parameters sections say the types
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False

html_theme = "pydata_sphinx_theme"
html_title = "pvenvmap"
html_static_path: list[str] = []
html_theme_options = {"navigation_with_keys": False, "secondary_sidebar_items": ["page-toc"]}


class StaticScraper(Scraper):
    """PyVista's static scraper, for the plotters that have an image to give.

    An example that closes a plotter after writing a movie or drawing it into a figure leaves
    nothing to save; PyVista's scraper would fail on it.
    """

    def __call__(self, block, block_vars, gallery_conf):
        plotters = pv.plotting.plotter._ALL_PLOTTERS
        for key, plotter in list(plotters.items()):
            closed = plotter.render_window is None
            if closed and plotter.last_image is None and plotter._gif_filename is None:
                plotters.pop(key)
        return super().__call__(block, block_vars, gallery_conf)


OUTPUTS = Path(tempfile.mkdtemp(prefix="pvenvmap-gallery-"))


def example_arguments(gallery_conf: dict, script_vars: dict) -> list[str]:
    """Each example in its quick mode, writing its own files out of the source tree."""
    name = Path(script_vars["src_file"]).stem
    arguments = {
        "animation": ["--gif", str(OUTPUTS / "a.gif"), "--movie", str(OUTPUTS / "a.mp4")],
        "load_mesh": [pv.examples.examples.nutfile, "--output", str(OUTPUTS / "mesh.png")],
        "reflective_scene": ["--output", str(OUTPUTS / "r.png"), "--gif", str(OUTPUTS / "r.gif")],
    }.get(name, ["--output", str(OUTPUTS / f"{name}.png")])
    return ["--quick", *arguments]


sphinx_gallery_conf = {
    "examples_dirs": "../examples",
    "gallery_dirs": "gallery",
    "filename_pattern": r"\.py$",  # every example runs: its images are what it draws
    "image_scrapers": ("matplotlib", StaticScraper()),
    "reset_argv": example_arguments,
    "download_all_examples": False,
    "remove_config_comments": True,
    "within_subsection_order": "FileNameSortKey",
}

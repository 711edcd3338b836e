"""The example notebooks, executed headless as Jupyter would, with live reflections."""

from __future__ import annotations

import base64
import io
import itertools
from pathlib import Path

import imageio.v2 as imageio
import nbformat
import numpy as np
import pytest
from nbclient import NotebookClient

EXAMPLES = Path(__file__).parents[2] / "examples"


def execute(name: str, tmp_path) -> tuple[list[np.ndarray], str]:
    """Run a notebook; return its PNG outputs and its printed text."""
    notebook = nbformat.read(EXAMPLES / name, as_version=4)
    client = NotebookClient(
        notebook, timeout=300, kernel_name="python3", resources={"metadata": {"path": tmp_path}}
    )
    client.execute()
    images, text = [], []
    for cell in notebook.cells:
        for output in cell.get("outputs", []):
            assert output["output_type"] != "error", output.get("evalue")
            if output["output_type"] == "stream" and output["name"] == "stdout":
                text.append(output["text"])
            png = output.get("data", {}).get("image/png")
            if png:
                images.append(imageio.imread(io.BytesIO(base64.b64decode(png))))
    return images, "".join(text)


def disc(shape, centre, radius) -> np.ndarray:
    rows, cols = np.indices(shape[:2])
    return (rows - centre[0]) ** 2 + (cols - centre[1]) ** 2 < radius**2


@pytest.fixture(autouse=True)
def _environment(monkeypatch):
    monkeypatch.setenv("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")


def test_first_reflection_shows_the_scene_and_follows_it(tmp_path):
    images, text = execute("first_reflection.ipynb", tmp_path)
    assert len(images) == 2 and images[0].shape == (240, 320, 3)
    assert "localized" in text and "radii" in text  # the choice, and why
    # The mirror sphere, 1 unit at 5 units under a 30-degree view: ~92 px across the centre.
    mirror = disc(images[0].shape, (120, 160), 80)
    red = (images[0][..., 0] > 200) & (images[0][..., 1] < 140)
    assert red[mirror].sum() > 50  # the cube, seen in the mirror
    moved = np.abs(images[0].astype(int) - images[1].astype(int)).max(axis=-1) > 40
    assert moved[mirror].mean() > 0.01  # the reflection followed the cube


def test_parameter_sweep_draws_every_level_with_its_reflection(tmp_path):
    images, text = execute("parameter_sweep.ipynb", tmp_path)
    assert len(images) == 3
    assert text.count("level") == 3
    for a, b in itertools.pairwise(images):
        assert np.mean(np.abs(a.astype(int) - b.astype(int)).max(axis=-1) > 40) > 0.01
    assert all(image.std() > 20 for image in images)

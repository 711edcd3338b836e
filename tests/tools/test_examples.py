"""The examples users copy, run as a user runs them (quick mode), with a live reflection."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import imageio.v2 as imageio
import numpy as np
import pytest
import trimesh

EXAMPLES = Path(__file__).parents[2] / "examples"


def run(*args, cwd) -> str:
    env = {**os.environ, "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow"}
    result = subprocess.run(
        [sys.executable, *map(str, args)], cwd=cwd, env=env, capture_output=True, text=True
    )
    assert result.returncode == 0, result.stderr[-2000:]
    assert "ERR|" not in result.stderr and "Traceback" not in result.stderr, result.stderr
    return result.stdout


def changed_fraction(a, b) -> float:
    return float(np.mean(np.abs(a.astype(int) - b.astype(int)).max(axis=-1) > 30))


def test_scientific_isosurface_reflects_its_slices(tmp_path):
    script = EXAMPLES / "scientific_isosurface.py"
    out = run(script, "--quick", "--output", tmp_path / "live.png", cwd=tmp_path)
    assert "method: localized" in out  # it folds: auto gives it the map that sees itself
    run(script, "--quick", "--plain", "--output", tmp_path / "plain.png", cwd=tmp_path)
    live, plain = (imageio.imread(tmp_path / f"{n}.png") for n in ("live", "plain"))
    assert live.shape == (240, 320, 3) and live.std() > 20
    assert changed_fraction(live, plain) > 0.03  # the surface shows the slices, not its grey


def test_seed_stages_draws_each_stage(tmp_path):
    out = tmp_path / "stages.png"
    run(EXAMPLES / "seed_stages.py", "--quick", "--output", out, cwd=tmp_path)
    figure = imageio.imread(out)[..., :3]
    assert figure.shape[1] > 3 * figure.shape[0]  # four panels side by side
    quarters = np.array_split(figure, 4, axis=1)
    assert all(q.std() > 20 for q in quarters)  # none blank


def test_reflective_scene_writes_its_image_and_orbit(tmp_path):
    png, gif = tmp_path / "r.png", tmp_path / "r.gif"
    out = run(
        EXAMPLES / "reflective_scene.py", "--quick", "--output", png, "--gif", gif, cwd=tmp_path
    )
    assert "method: localized" in out  # the floor is near: auto follows rays from the surface
    frames = imageio.mimread(gif)
    assert len(frames) == 8 and imageio.imread(png).shape == (240, 320, 3)
    assert changed_fraction(frames[0][..., :3], frames[4][..., :3]) > 0.05


def test_animation_writes_a_gif_and_a_movie_whose_reflection_moves(tmp_path):
    gif, movie = tmp_path / "a.gif", tmp_path / "a.mp4"
    run(EXAMPLES / "animation.py", "--quick", "--gif", gif, "--movie", movie, cwd=tmp_path)
    frames = imageio.mimread(gif)
    assert len(frames) == 6
    assert changed_fraction(frames[0][..., :3], frames[3][..., :3]) > 0.01
    assert movie.stat().st_size > 1000


@pytest.mark.parametrize("suffix", [".stl", ".off", ".glb"])
def test_a_mesh_file_becomes_a_mirror(tmp_path, suffix):
    """.stl through PyVista's reader, .off and .glb through trimesh's."""
    path = tmp_path / f"blob{suffix}"
    trimesh.creation.icosphere(subdivisions=3).export(path)
    script = EXAMPLES / "load_mesh.py"
    run(script, path, "--quick", "--output", tmp_path / "live.png", cwd=tmp_path)
    run(script, path, "--quick", "--plain", "--output", tmp_path / "plain.png", cwd=tmp_path)
    live, plain = (imageio.imread(tmp_path / f"{n}.png") for n in ("live", "plain"))
    assert changed_fraction(live, plain) > 0.03


def test_the_demo_takes_a_mesh_from_a_path(tmp_path):
    path = tmp_path / "blob.ply"
    trimesh.creation.icosphere(subdivisions=3).export(path)
    out = run(
        "-m",
        "pvenvmap",
        "demo",
        "--mesh",
        path,
        "--output",
        tmp_path / "d.png",
        "--no-window",
        cwd=tmp_path,
    )
    assert "wrote" in out and imageio.imread(tmp_path / "d.png").std() > 20


def test_the_demo_scene_mirrors_its_sphere_or_the_mesh_it_is_given(make_plotter):
    import pyvista as pv

    from pvenvmap.tools.scenes import add_demo_scene

    pl = make_plotter()
    mirror = add_demo_scene(pl)
    assert (
        mirror.mapper.dataset.n_points
        == pv.Sphere(radius=1.2, theta_resolution=96, phi_resolution=96).n_points
    )
    assert len(pl.reflections) == 1  # the torus and the other objects stay plain
    blob = pv.Icosphere(nsub=2)
    pl2 = make_plotter()
    assert add_demo_scene(pl2, mesh=blob).mapper.dataset.n_points == blob.n_points

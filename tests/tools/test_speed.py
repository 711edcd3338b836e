"""Doing no work the scene does not need: policies, detail, proxies, the benchmark."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import pyvista as pv

from pvenvmap.tools import bench, chart, readback
from pvenvmap.tools.scenes import ROOM_CAMERAS


def counting_plotter(**options):
    pl = pv.Plotter(off_screen=True, window_size=(160, 160))
    pl.remove_all_lights()
    pl.add_light(pv.Light(position=(5, 5, 5), light_type="scene light"))
    other = pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection=options)
    pl.camera_position = ROOM_CAMERAS[0]
    pl.screenshot()
    return pl, actor, other, pl.reflections[actor]


def _scale_data(pl, actor, other):
    dataset = other.mapper.dataset
    dataset.points = dataset.points * 1.1


CHANGES = {
    "nothing": (lambda pl, actor, other: None, False),
    "property": (lambda pl, actor, other: setattr(other.prop, "color", "blue"), True),
    "transform": (lambda pl, actor, other: setattr(other, "position", (3, 1, 0)), True),
    "visibility": (lambda pl, actor, other: other.SetVisibility(False), True),
    "added": (lambda pl, actor, other: pl.add_mesh(pv.Cone(center=(0, 3, 0))), True),
    "removed": (lambda pl, actor, other: pl.remove_actor(other), True),
    "data": (_scale_data, True),
    "background": (lambda pl, actor, other: setattr(pl, "background_color", "black"), True),
    "reflector-moved": (lambda pl, actor, other: setattr(actor, "position", (0, 0, 1)), True),
    # turning the reflector in place: same centroid, same environment
    "reflector-rotated": (lambda pl, actor, other: actor.rotate_z(30), False),
}


@pytest.mark.parametrize("name", list(CHANGES))
def test_auto_recaptures_exactly_when_the_reflection_changes(name, frame):
    change, recaptures = CHANGES[name]
    pl, actor, other, reflection = counting_plotter()
    before = reflection.captures
    change(pl, actor, other)
    frame(pl)
    pl.close()
    assert (reflection.captures > before) is recaptures


def test_view_dependence_per_method(frame):
    for method, expected in (("spheremap", True), ("cubemap", False)):
        # a fixed face size: under "auto" a dolly changes the size on screen
        pl, _, _, reflection = counting_plotter(method=method, resolution=64)
        before = reflection.captures
        pl.camera.azimuth = 40
        frame(pl)
        moved = reflection.captures > before
        before = reflection.captures
        pl.camera.position = np.array(pl.camera.position) * 1.3  # dolly: same orientation
        frame(pl)
        dolly = reflection.captures > before
        pl.close()
        assert moved is expected, method
        assert not dolly, method


def test_policies(frame):
    counts = {}
    for policy in ("always", "once", "manual"):
        pl, _, _, reflection = counting_plotter(update=policy)
        for _ in range(3):
            frame(pl)
        counts[policy] = reflection.captures
        if policy == "manual":
            pl.reflections.request_update()
            frame(pl)
            counts["manual_after_request"] = reflection.captures
        pl.close()
    assert counts == {"always": 4, "once": 1, "manual": 1, "manual_after_request": 2}


def test_auto_resolution_follows_size_on_screen(frame):
    pl = pv.Plotter(off_screen=True, window_size=(400, 400))
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    actor = pl.add_mesh(pv.Sphere(radius=0.5), dynamic_reflection=True)
    reflection = pl.reflections[actor]
    sizes = []
    for distance in (40.0, 6.0, 2.0):
        pl.camera_position = [(0, -distance, 0), (0, 0, 0), (0, 0, 1)]
        frame(pl)
        sizes.append(reflection.face_size)
    pl.close()
    assert sizes[0] == 32 and sizes[0] < sizes[1] < sizes[2] <= 400


def test_heavy_actors_are_proxied_and_specks_skipped(frame):
    pl = pv.Plotter(off_screen=True, window_size=(200, 200))
    heavy = pv.Sphere(radius=2.0, center=(6, 0, 0), theta_resolution=400, phi_resolution=400)
    heavy_actor = pl.add_mesh(heavy, color="tomato")
    speck = pl.add_mesh(pv.Sphere(radius=1e-3, center=(0, 30, 0)), color="white")
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"resolution": 64})
    frame(pl)
    reflection = pl.reflections[actor]
    drawn = reflection.drawn_props
    assert heavy_actor not in drawn and speck not in drawn
    proxy = next(p for p in drawn if p.GetProperty() is heavy_actor.GetProperty())
    assert proxy.GetMapper().GetInput().GetNumberOfCells() < heavy.n_cells / 10
    assert reflection.proxies.built == 1
    frame(pl)
    assert reflection.proxies.built == 1  # cached
    heavy.points[:] += (0.0, 0.5, 0.0)
    heavy.Modified()
    frame(pl)
    assert reflection.proxies.built == 2  # rebuilt when the data changed
    heavy_actor.SetPosition(0.0, 1.5, 0.0)
    frame(pl)
    proxy = next(p for p in reflection.drawn_props if p.GetProperty() is heavy_actor.GetProperty())
    moved = np.array([[proxy.GetMatrix().GetElement(i, j) for j in range(4)] for i in range(4)])
    assert np.allclose(moved[:3, 3], (0.0, 1.5, 0.0))  # the proxy follows the actor's transform
    assert reflection.proxies.built == 2
    pl.close()


def test_decimate_off_draws_everything(frame):
    pl = pv.Plotter(off_screen=True, window_size=(200, 200))
    heavy_actor = pl.add_mesh(pv.Sphere(center=(6, 0, 0), theta_resolution=400, phi_resolution=400))
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"resolution": 64, "decimate": False})
    frame(pl)
    assert heavy_actor in pl.reflections[actor].drawn_props
    pl.close()


def test_readback_baseline_renders_the_same_reflection(room, frame):
    readback.register()
    images = {}
    for name in ("spheremap", "readback"):
        pl, _ = room(method=name)
        pl.camera_position = ROOM_CAMERAS[1]
        images[name] = frame(pl).astype(float)
        pl.close()
    assert np.mean(np.abs(images["spheremap"] - images["readback"]) > 8) < 0.002


def test_bench_and_chart_quick_runs_write_their_outputs(tmp_path):
    frames = bench.frame_ratios(window=(160, 120), face=32, triangles=5_000, repeats=5)
    for ratios in (frames, frames["cold"]):
        for key in (
            "update_over_six_faces",
            "update_from_idle_over_six_faces",
            "idle_over_plain",
            "readback_over_gpu",
            "reflectors_2_over_1",
            "reflectors_4_over_1",
        ):
            assert np.isfinite(ratios[key])
    # tiny faces make single ratios noisy; the medians still order as they must
    ms = frames["ms"]
    assert ms["idle"] < ms["live"] < ms["live_x4"]
    assert ms["plain_x4"] < ms["live_x4"]
    assert ms["six_faces"] > 0
    mirrors = bench.method_ratios(window=(160, 120), face=32, triangles=5_000, repeats=2)
    for key in (
        "localized_update_over_cubemap",
        "localized_idle_over_cubemap_idle",
        "planar_update_over_one_render",
    ):
        # one or two rounds of tiny frames: a difference of two frames can come
        # out negative, as the frame ratios above can; finite is what holds
        assert np.isfinite(mirrors[key])
    assert all(ms > 0 for ms in mirrors["ms"].values())
    defaults = bench.default_ratios(window=(160, 120), rounds=2)
    assert set(defaults) == {
        "default_still_over_plain",
        "default_drag_over_plain",
        "default_orbit_over_spheremap",
    }
    assert all(np.isfinite(v) and v > 0 for v in defaults.values())
    glossy = bench.glossy_ratios(window=(160, 120), rounds=2)
    assert set(glossy) == {"glossy_update_over_mirror", "glossy_idle_over_mirror"}
    assert all(np.isfinite(v) and v > 0 for v in glossy.values())
    points = chart.run(
        sizes=(32,),
        scenes=("far",),
        methods=("spheremap", "cubemap", "auto"),
        window=96,
        frames=1,
        roughnesses=(0.5,),
        rough_scenes=("far",),
        rough_sizes=(32,),
    )
    files = chart.write(points, {}, tmp_path)
    data = json.loads(Path(files["chart.json"]).read_text())
    # 3 mirrors, the default's interactive frame, 3 rough points
    assert len(data["points"]) == 7 and data["pareto_front"]["far"]
    dragged = [p for p in data["points"] if p["method"] == "auto (interactive)"]
    assert len(dragged) == 1 and np.isfinite(dragged[0]["psnr"])
    # the roughness axis: its own panel, its points against the glossy truth
    assert data["pareto_front"]["far, roughness 0.5"]
    rough = [p for p in data["points"] if p["roughness"] == 0.5]
    assert len(rough) == 3 and all(np.isfinite(p["psnr"]) for p in rough)
    assert (tmp_path / "chart.png").stat().st_size > 1000


def test_pareto_front():
    assert chart.pareto_front([(1, 5), (2, 3), (3, 4), (0.5, 9)]) == [0, 1, 3]


def test_the_sixteen_reflector_measurement_runs_in_its_own_process():
    """``pvenvmap bench``'s sixteen mirrors (full run only): one variant's numbers."""
    from pvenvmap.tools import many_reflectors

    result = many_reflectors.run("spheremap")
    assert set(result) == {"first_frame", "idle", "drag", "orbit"}
    assert result["first_frame"] > 0.0
    # sixteen spheremap mirrors recapture on a scripted orbit, and not while idle
    assert result["orbit"] > 1.5 * result["idle"]

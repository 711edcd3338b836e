"""A PBR reflector's material in its reflection: Fresnel, roughness, highlights.

The pictures are checked against the model's own prediction (:mod:`pvenvmap.geometry.ggx`)
for the geometry of each pixel: a parallel camera looks along +y at a unit sphere, so the
pixel at (x, z) on screen sees the normal (x, -sqrt(1 - x^2 - z^2), z).
"""

from __future__ import annotations

import imageio.v3 as iio
import numpy as np
import pytest
import pyvista as pv

import pvenvmap
from pvenvmap.geometry import ggx

SIZE = 200
SCALE = 1.25  # parallel scale: the sphere's radius is SIZE / 2 / SCALE pixels


def _plotter(environment_image, tmp_path, *, lights=False):
    path = tmp_path / "environment.png"
    iio.imwrite(path, environment_image)
    pl = pv.Plotter(
        off_screen=True, window_size=(SIZE, SIZE), lighting="light kit" if lights else "none"
    )
    # the image's up is the environment frame's; this scene is z-up
    pl.renderer.SetEnvironmentUp(0.0, 0.0, 1.0)
    pl.renderer.SetEnvironmentRight(1.0, 0.0, 0.0)
    pl.camera_position = [(0, -6, 0), (0, 0, 0), (0, 0, 1)]
    pl.enable_parallel_projection()
    pl.camera.parallel_scale = SCALE
    return pl, path


def _normal_at(row, column):
    radius = SIZE / 2 / SCALE
    x = (column + 0.5 - SIZE / 2) / radius
    z = (SIZE / 2 - row - 0.5) / radius
    return np.array([x, -np.sqrt(max(1.0 - x * x - z * z, 0.0)), z])


def _sphere():
    return pv.Sphere(radius=1.0, theta_resolution=120, phi_resolution=120)


@pytest.mark.parametrize("method", ["cubemap", "spheremap", "localized"])
def test_a_black_dielectric_shows_the_fresnel_rim_the_model_predicts(tmp_path, method):
    """Before, a dielectric (metallic 0) was the same sharp mirror as a metal: no rim."""
    white = np.full((64, 128, 3), 255, np.uint8)
    pl, path = _plotter(white, tmp_path)
    pl.add_mesh(
        _sphere(),
        pbr=True,
        metallic=0.0,
        roughness=0.0,
        color="black",
        dynamic_reflection={"method": method, "environment": path},
    )
    image = pl.screenshot().astype(float) / 255.0
    pl.close()
    rows = np.arange(SIZE // 2, SIZE // 2 + int(0.95 * SIZE / 2 / SCALE), 4)
    n_dot_v = np.array([-_normal_at(r, SIZE // 2)[1] for r in rows])
    ones = np.ones((len(rows), 3))
    expected = ggx.environment_colour(
        ones, ones, base=(0, 0, 0), metallic=0.0, roughness=0.0, n_dot_v=n_dot_v
    )[:, 0]
    got = image[rows, SIZE // 2].mean(axis=1)
    assert np.abs(got - expected).max() < 0.06, np.c_[n_dot_v, got, expected]
    # the rim brighter than the centre by what the model says (0.25 -> 0.45 here)
    assert got[-1] - got[0] > 0.8 * (expected[-1] - expected[0]) > 0.1


def _cosine_sky_share(normals, count=4096):
    """The cosine-weighted share of the upper hemisphere (the white sky) about each normal."""
    u = ggx.hammersley(count)
    phi, cos_t = 2.0 * np.pi * u[:, 0], np.sqrt(1.0 - u[:, 1])
    sin_t = np.sqrt(u[:, 1])
    local = np.stack([sin_t * np.cos(phi), sin_t * np.sin(phi), cos_t], axis=1)
    out = []
    for n in normals:
        n = np.asarray(n) / np.linalg.norm(n)
        t = np.cross([0.0, 0.0, 1.0] if abs(n[2]) < 0.999 else [1.0, 0.0, 0.0], n)
        t /= np.linalg.norm(t)
        b = np.cross(n, t)
        z = local @ np.array([t[2], b[2], n[2]])
        out.append(np.mean(z > 0.0))
    return np.array(out)


@pytest.mark.parametrize("roughness", [0.0, 0.2, 0.5])
def test_roughness_blurs_a_sharp_horizon_as_wide_as_the_ggx_lobe(tmp_path, roughness):
    """Before, ``roughness=0.4`` gave the same sharp mirror as 0, with no warning."""
    sky = np.zeros((128, 256, 3), np.uint8)
    sky[:64] = 255  # the top half of the image: above the horizon
    pl, path = _plotter(sky, tmp_path)
    actor = pl.add_mesh(
        _sphere(),
        pbr=True,
        metallic=1.0,
        roughness=roughness,
        color="white",
        dynamic_reflection={"method": "cubemap", "environment": path},
    )
    image = pl.screenshot().astype(float) / 255.0
    face_size = pl.reflections[actor].method.face_size
    pl.close()
    column = SIZE // 2
    radius = SIZE / 2 / SCALE
    rows = np.arange(int(SIZE / 2 - 0.9 * radius), int(SIZE / 2 + 0.9 * radius))
    elevations, n_dot_v = [], []
    for row in rows:
        n = _normal_at(row, column)
        d = np.array([0.0, 1.0, 0.0])
        r = d - 2.0 * (d @ n) * n
        elevations.append(np.arcsin(np.clip(r[2], -1, 1)))
        n_dot_v.append(-n[1])
    # A white metal: in linear colour the split sum's FssEss times the glossy sky plus its
    # multi-scatter share of the irradiance (ggx.environment_colour), here in one step
    # for a sky of 0 and 1 with the irradiance about each normal.
    n_dot_v = np.array(n_dot_v)
    blur = ggx.horizon_blur(elevations, roughness)
    irradiance = _cosine_sky_share([_normal_at(row, column) for row in rows])
    expected = ggx.environment_colour(
        blur[:, None] * np.ones(3),
        irradiance[:, None] * np.ones(3),
        base=(1.0, 1.0, 1.0),
        metallic=1.0,
        roughness=roughness,
        n_dot_v=n_dot_v,
    )[:, 0]
    got = image[rows, column].mean(axis=1)
    assert np.abs(got - expected).mean() < 0.04, np.abs(got - expected).mean()

    def width(profile):  # rows from 10% to 90% of the way, in linear colour
        linear = profile**2.2
        level = (linear - linear.min()) / max(linear.max() - linear.min(), 1e-6)
        return np.count_nonzero((level > 0.1) & (level < 0.9))

    assert abs(width(got) - width(expected)) <= max(3, 0.25 * width(expected)), (
        width(got),
        width(expected),
    )
    if roughness >= 0.5:
        assert face_size == ggx.face_size_for(roughness)  # a rough map is a small one


def test_a_chrome_ball_shows_the_light_where_the_half_vector_is_its_normal(tmp_path):
    """Before, the scene's lights showed nowhere in a perfect mirror."""
    black = np.zeros((64, 128, 3), np.uint8)
    pl, path = _plotter(black, tmp_path)
    light = pv.Light(position=(4.0, -4.0, 4.0), focal_point=(0, 0, 0), light_type="scene light")
    light.positional = False
    pl.add_light(light)
    pl.add_mesh(
        _sphere(),
        pbr=True,
        metallic=1.0,
        roughness=0.0,
        color="white",
        dynamic_reflection={"method": "cubemap", "environment": path},
    )
    image = pl.screenshot().astype(float).mean(axis=2)
    pl.close()
    yy, xx = np.mgrid[0:SIZE, 0:SIZE]
    inside = np.hypot(yy + 0.5 - SIZE / 2, xx + 0.5 - SIZE / 2) < 0.98 * SIZE / 2 / SCALE
    image = np.where(inside, image, 0.0)
    to_light = np.array([1.0, -1.0, 1.0]) / np.sqrt(3.0)
    half = to_light + np.array([0.0, -1.0, 0.0])
    half /= np.linalg.norm(half)
    radius = SIZE / 2 / SCALE
    column = SIZE / 2 + half[0] * radius - 0.5
    row = SIZE / 2 - half[2] * radius - 0.5
    peak = np.unravel_index(np.argmax(image), image.shape)
    assert image[peak] > 200
    assert np.hypot(peak[0] - row, peak[1] - column) < 3.0, (peak, (row, column))
    assert np.median(image[inside]) < 40  # the rest reflects the black environment


def test_a_material_change_reshades_and_reblurs(tmp_path):
    sky = np.zeros((128, 256, 3), np.uint8)
    sky[:64] = 255
    pl, path = _plotter(sky, tmp_path)
    actor = pl.add_mesh(
        _sphere(),
        pbr=True,
        metallic=1.0,
        roughness=0.0,
        color="white",
        dynamic_reflection={"method": "cubemap", "environment": path},
    )
    sharp = pl.screenshot().astype(float)
    actor.prop.roughness = 0.5
    pl.render()  # PyVista's screenshot() reads the last frame when only a property changed
    rough = pl.screenshot().astype(float)
    actor.prop.roughness = 0.0
    pl.render()
    again = pl.screenshot().astype(float)
    pl.close()
    assert np.abs(rough - sharp).max() > 60
    assert np.abs(again - sharp).max() < 3


def test_without_pbr_the_reflectivity_mix_is_as_before():
    pl = pv.Plotter(off_screen=True, window_size=(120, 120))
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": "cubemap"})
    pl.screenshot()
    variant = pl.reflections[actor].method.variant
    pl.close()
    assert not variant.pbr
    assert pvenvmap.ReflectionOptions().reflectivity == 1.0


def test_a_rough_flat_reflector_is_localized_under_auto_and_planar_warns_from_035():
    pl = pv.Plotter(off_screen=True, window_size=(120, 120))
    pl.add_mesh(pv.Cube(center=(0, 0, 1)), color="red")
    floor = pl.add_mesh(
        pv.Plane(i_size=4, j_size=4),
        pbr=True,
        metallic=1.0,
        roughness=0.4,
        dynamic_reflection=True,
    )
    assert pl.reflections[floor].method.name == "localized"
    assert "rough" in pl.reflections[floor].reason
    with pytest.warns(pvenvmap.ReflectionAccuracyWarning, match="outside that view"):
        pl.add_mesh(
            pv.Plane(center=(0, 0, -1), i_size=4, j_size=4),
            pbr=True,
            roughness=0.4,
            dynamic_reflection={"method": "planar"},
        )
    pl.close()


@pytest.mark.parametrize(("roughness", "method"), [(0.2, "localized"), (0.6, "cubemap")])
def test_auto_gives_a_rough_reflector_near_objects_the_cube_map(roughness, method):
    pl = pv.Plotter(off_screen=True, window_size=(120, 120))
    pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
    actor = pl.add_mesh(pv.Sphere(), pbr=True, roughness=roughness, dynamic_reflection=True)
    pl.screenshot()
    chosen = pl.reflections[actor].method.name
    actor.prop.roughness = 0.0  # chosen again when the material changes
    pl.render()
    again = pl.reflections[actor].method.name
    pl.close()
    assert chosen == method
    assert again == "localized"


def test_a_rough_planar_mirror_blurs_what_is_far_from_it_and_keeps_what_touches_it():
    """The blur of a flat mirror's view grows with the distance from the mirror to what it
    reflects (render/planar_blur.py): the base of a post standing on the mirror stays
    sharp in the reflection, its top (far from the mirror) spreads."""

    def render(roughness):
        pl = pv.Plotter(off_screen=True, window_size=(200, 200), lighting="none")
        pl.background_color = "white"
        pl.add_mesh(
            pv.Cube(center=(0, 0, 1.5), x_length=0.4, y_length=0.4, z_length=3),
            color="black",
            lighting=False,
        )
        pl.add_mesh(
            pv.Plane(i_size=8, j_size=8),
            pbr=True,
            metallic=1.0,
            roughness=roughness,
            color="white",
            dynamic_reflection={"method": "planar"},
        )
        pl.camera_position = [(0, -9, 4), (0, 0, -1.0), (0, 0, 1)]
        pl.render()
        image = pl.screenshot().astype(float).mean(axis=2)
        pl.close()
        return image

    sharp, rough = render(0.0), render(0.25)
    columns = slice(80, 120)
    # the post itself is the same in both: its reflection begins where they part
    parted = np.flatnonzero(np.abs(rough[:, columns] - sharp[:, columns]).max(axis=1) > 30)
    contact = int(parted.min())
    bottom = int(np.flatnonzero((sharp[:, columns] < 60).any(axis=1)).max())
    near_row, far_row = contact + 2, bottom - 4

    centre = 100
    # near the contact the reflection is as dark as the post; far from it the lobe has
    # spread the post's darkness over a wide stretch of the mirror (measured: 0 -> 193)
    assert rough[near_row, centre] < 60
    assert rough[far_row, centre] > sharp[far_row, centre] + 100


def test_the_seeds_per_vertex_method_blurs_a_rough_material_too(tmp_path):
    """``spheremap_vertex`` keeps the seed's texgen (no PBR shading per fragment) but its
    sphere map is remapped from the GGX-convolved atlas."""
    sky = np.zeros((128, 256, 3), np.uint8)
    sky[:64] = 255
    widths = []
    for roughness in (0.0, 0.5):
        pl, path = _plotter(sky, tmp_path)
        pl.add_mesh(
            _sphere(),
            pbr=True,
            metallic=1.0,
            roughness=roughness,
            dynamic_reflection={"method": "spheremap_vertex", "environment": path},
        )
        column = pl.screenshot().astype(float).mean(axis=2)[:, SIZE // 2]
        pl.close()
        inside = column[
            int(SIZE / 2 - 0.8 * SIZE / 2 / SCALE) : int(SIZE / 2 + 0.8 * SIZE / 2 / SCALE)
        ]
        widths.append(np.count_nonzero((inside > 30) & (inside < 225)))
    assert widths[1] > widths[0] + 10, widths


def test_turning_pbr_on_at_run_time_recaptures_for_the_irradiance():
    pl = pv.Plotter(off_screen=True, window_size=(120, 120))
    pl.add_mesh(pv.Cube(center=(3, 0, 0)), color="red")
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection=True)
    reflection = pl.reflections[actor]
    pl.screenshot()
    before = reflection.captures
    actor.prop.interpolation = "pbr"
    actor.prop.metallic = 0.0
    pl.render()
    variant, captures = reflection.method.variant, reflection.captures
    irradiance = reflection.method.glossy.irradiance_target.size
    pl.close()
    assert variant.pbr and captures == before + 1
    assert irradiance == (24, 16)  # made by the capture, not the 1-px placeholder


def test_a_colour_mapped_metal_is_tinted_by_its_scalars_as_vtks_pbr_tints_it(tmp_path):
    """The albedo is VTK's own diffuse colour: the scalars' colours on a metal tint its
    reflection (the upper half red, the lower blue), in a white environment."""
    white = np.full((64, 128, 3), 255, np.uint8)
    pl, path = _plotter(white, tmp_path)
    sphere = _sphere()
    sphere["up"] = (sphere.points[:, 2] > 0).astype(float)
    pl.add_mesh(
        sphere,
        scalars="up",
        cmap=["blue", "red"],
        show_scalar_bar=False,
        pbr=True,
        metallic=1.0,
        roughness=0.0,
        dynamic_reflection={"method": "cubemap", "environment": path},
    )
    image = pl.screenshot().astype(int)
    pl.close()
    top, bottom = image[SIZE // 2 - 30, SIZE // 2], image[SIZE // 2 + 30, SIZE // 2]
    assert top[0] > 150 and top[2] < 60, top
    assert bottom[2] > 150 and bottom[0] < 60, bottom


def test_a_mirrors_material_changed_shows_in_the_other_mirrors_map_at_once():
    """Each reflection brought its program up to its material in its own turn of the frame:
    a mirror updated before another whose metallic changed drew it, in its map, with the
    old material, for good (101 pixels of it off a fresh plotter's).  Every reflection's
    program now follows its material before any of the frame's captures."""

    def scene():
        pl = pv.Plotter(off_screen=True, window_size=(200, 150))
        pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
        pl.add_mesh(pv.Plane(center=(0, 0, -1.2), i_size=8, j_size=8), color="tan")
        pl.add_mesh(pv.Sphere(radius=0.6, center=(-0.8, 0, 0)), dynamic_reflection=True)
        other = pl.add_mesh(
            pv.Sphere(radius=0.6, center=(0.8, 0.3, 0)),
            dynamic_reflection=True,
            pbr=True,
            metallic=1.0,
            roughness=0.2,
        )
        pl.camera_position = [(4, -4, 2.5), (0, 0, 0), (0, 0, 1)]
        return pl, other

    pl, other = scene()
    pl.screenshot()
    other.prop.metallic = 0.3
    for _ in range(3):
        pl.render()
    changed = pl.screenshot().astype(int)
    pl.close()
    fresh, other = scene()
    other.prop.metallic = 0.3
    fresh.screenshot()
    fresh.render()  # the first of two mirrors that see each other follows the other's map
    expected = fresh.screenshot().astype(int)
    fresh.close()
    assert np.count_nonzero(np.abs(changed - expected).max(axis=-1) > 8) <= 5

"""What lies behind the objects, in the mirror: environment textures, images, the studio.

Each test renders a real scene and checks the mirror's pixels against what the source
predicts for the reflected direction there (or against VTK's own PBR mirror of the same
environment, for ``set_environment_texture``).
"""

from __future__ import annotations

import imageio.v3 as iio
import numpy as np
import pytest
import pyvista as pv

import pvenvmap

SIZE = 200
HALF = SIZE // 2
# The sphere's radius on screen from (0, -6, 0) at a 30-degree view angle, in pixels.
RADIUS_PX = SIZE / 2 / np.tan(np.radians(15.0)) / np.sqrt(35.0)
COLOURS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (0, 255, 255), (255, 0, 255)]


def _face(colour):
    image = np.empty((16, 16, 3), np.uint8)
    image[:] = colour
    image[:8, :8] = (np.array(colour) * 0.5).astype(np.uint8)  # a dark corner: orientation
    return pv.Texture(image).to_image()


@pytest.fixture(scope="module")
def cube_map():
    texture = pv.Texture([_face(c) for c in COLOURS])
    texture.mipmap = texture.interpolate = True  # VTK's prefilter warns without
    return texture


@pytest.fixture(scope="module")
def lat_long():
    height, width = 64, 128
    v, u = np.mgrid[0:height, 0:width]
    image = np.zeros((height, width, 3), np.uint8)
    image[..., 0] = u * 255 // width
    image[..., 1] = v * 255 // height
    image[..., 2] = np.where((u // 16 + v // 16) % 2 == 0, 255, 0)
    texture = pv.Texture(image)
    texture.mipmap = texture.interpolate = True
    return texture


def _sphere():
    return pv.Sphere(radius=1.0, theta_resolution=60, phi_resolution=60)


def _view(pl):
    pl.camera_position = [(0, -6, 0), (0, 0, 0), (0, 0, 1)]
    pl.camera.view_angle = 30.0


def _cheap_ibl(pl):
    # VTK's own prefilter at its defaults takes about 28 s on llvmpipe.
    pl.renderer.GetEnvMapPrefiltered().SetPrefilterMaxSamples(16)
    pl.renderer.GetEnvMapPrefiltered().SetPrefilterLevels(2)
    pl.renderer.SetUseSphericalHarmonics(False)
    pl.renderer.GetEnvMapIrradiance().SetIrradianceSize(8)


def _environment_mirror(texture, **mesh):
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    pl.set_environment_texture(texture)
    _cheap_ibl(pl)
    actor = pl.add_mesh(_sphere(), **mesh)
    _view(pl)
    image = pl.screenshot().astype(float)
    reason = pl.reflections[actor].reason if actor in pl.reflections else ""
    pl.close()
    return image, reason


@pytest.fixture(scope="module")
def vtk_pbr_of_cube_map(cube_map):
    return _environment_mirror(cube_map, pbr=True, metallic=1.0, roughness=0.0)[0]


def _mirror_pixels(image):
    yy, xx = np.mgrid[0:SIZE, 0:SIZE]
    return np.hypot(yy - HALF + 0.5, xx - HALF + 0.5) < 0.9 * RADIUS_PX


@pytest.mark.parametrize("method", ["auto", "spheremap", "cubemap", "localized"])
def test_an_environment_texture_shows_in_the_mirror_as_vtks_pbr_mirror_shows_it(
    cube_map, vtk_pbr_of_cube_map, method
):
    """Before, a dynamic mirror showed the plain background: 0.17 of its pixels agreed with
    VTK's PBR mirror.  VTK's PBR dims a mirror a little (its split-sum lookup table at
    roughness 0), so hues are compared."""
    image, reason = _environment_mirror(cube_map, dynamic_reflection={"method": method})
    inside = _mirror_pixels(image)
    ours, vtks = image[inside], vtk_pbr_of_cube_map[inside]
    hue = lambda c: c / np.maximum(c.max(axis=1, keepdims=True), 1.0)  # noqa: E731
    agree = np.mean(np.abs(hue(ours) - hue(vtks)).max(axis=1) < 0.25)
    assert agree > 0.9, agree
    assert "the environment texture" in reason


def test_an_equirectangular_environment_texture_shows_as_vtks_pbr_mirror_shows_it(lat_long):
    """VTK's PBR takes a texture not marked sRGB as linear and writes ``c ** (1/2.2)``."""
    vtks = _environment_mirror(lat_long, pbr=True, metallic=1.0, roughness=0.0)[0]
    ours = _environment_mirror(lat_long, dynamic_reflection={"method": "cubemap"})[0]
    inside = _mirror_pixels(ours)
    difference = np.abs(ours[inside] - vtks[inside]).max(axis=1)
    assert np.mean(difference < 60) > 0.9, np.mean(difference < 60)


def test_the_environment_option_takes_a_texture_as_a_skybox_of_it_shows(cube_map):
    """``environment=texture`` is the world around the mirror: what a skybox of it shows
    (``set_environment_texture`` follows VTK's PBR mirror instead)."""
    images = []
    for environment in ("skybox", cube_map):
        pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
        if isinstance(environment, str):
            pl.add_actor(cube_map.to_skybox())
            environment = "scene"
        actor = pl.add_mesh(
            _sphere(), dynamic_reflection={"method": "cubemap", "environment": environment}
        )
        _view(pl)
        pl.renderer.SetBackground(1.0, 1.0, 1.0)
        images.append(pl.screenshot().astype(float))
        reason = pl.reflections[actor].reason
        pl.close()
    assert "environment= texture" in reason
    inside = _mirror_pixels(images[0])
    difference = np.abs(images[0][inside] - images[1][inside]).max(axis=1)
    # nearest texels of a 16-px face resampled into the lat-long texture: the face's
    # edges and its dark corner's fall a texel apart (a turned map agrees on 0.31)
    assert np.mean(difference < 30) > 0.95, np.mean(difference < 30)


def _two_colour_image(path):
    image = np.zeros((64, 128, 3), np.uint8)
    image[:32] = (200, 40, 40)  # the top half red
    image[32:] = (40, 40, 200)
    iio.imwrite(path, image)
    return image


@pytest.mark.parametrize("method", ["spheremap", "localized", "planar"])
def test_an_image_file_environment_is_a_panorama_up_is_its_top(tmp_path, method):
    path = tmp_path / "sky.png"
    _two_colour_image(path)
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    # The image's up is the environment frame's (VTK's default: +y); this scene is z-up.
    pl.renderer.SetEnvironmentUp(0.0, 0.0, 1.0)
    pl.renderer.SetEnvironmentRight(1.0, 0.0, 0.0)
    if method == "planar":
        pl.add_mesh(
            pv.Plane(i_size=4, j_size=4),
            dynamic_reflection={"method": method, "environment": str(path)},
        )
        pl.camera_position = [(6, 0, 3), (0, 0, 0), (0, 0, 1)]
        image = pl.screenshot().astype(int)
        pl.close()
        # a floor mirror seen from above reflects the sky: the image's top half, red
        assert np.abs(image[HALF, HALF] - (200, 40, 40)).max() < 30, image[HALF, HALF]
        return
    pl.add_mesh(_sphere(), dynamic_reflection={"method": method, "environment": path})
    _view(pl)
    image = pl.screenshot().astype(int)
    pl.close()
    offset = int(0.8 * RADIUS_PX)
    # the rim above reflects the sky (red), the rim below the ground (blue)
    assert np.abs(image[HALF - offset, HALF] - (200, 40, 40)).max() < 30, image[HALF - offset]
    assert np.abs(image[HALF + offset, HALF] - (40, 40, 200)).max() < 30, image[HALF + offset]


def test_a_bad_environment_option_is_refused_by_name(tmp_path):
    with pytest.raises(FileNotFoundError, match="environment"):
        pvenvmap.ReflectionOptions(environment=str(tmp_path / "missing.png"))
    with pytest.raises(TypeError, match="environment"):
        pvenvmap.ReflectionOptions(environment=3)
    bad = tmp_path / "not-an-image.png"
    bad.write_text("no image here")
    pl = pv.Plotter(off_screen=True)
    with pytest.raises(ValueError, match="could not be read as an image"):
        pl.add_mesh(_sphere(), dynamic_reflection={"environment": bad})
    pl.close()


def _brightness_top_and_bottom(image):
    offset = int(0.6 * RADIUS_PX)
    return image[HALF - offset, HALF].mean(), image[HALF + offset, HALF].mean()


def test_a_mirror_with_nothing_around_it_reflects_the_studio_and_says_so():
    """``pv.Sphere().plot(dynamic_reflection=True)`` showed a disc of the background colour,
    0 of its pixels different from the background: the shape could not be seen."""
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    actor = pl.add_mesh(_sphere(), dynamic_reflection=True)
    _view(pl)
    image = pl.screenshot().astype(int)
    reason = pl.reflections[actor].reason
    inside = _mirror_pixels(image)
    differs = np.abs(image - image[2, 2]).max(axis=2) > 8
    assert differs[inside].mean() > 0.95
    assert "studio" in reason and "nothing else" in reason
    # the studio stays in the world: its floor below, its lights above, also after an orbit
    top, bottom = _brightness_top_and_bottom(image)
    assert top > bottom + 40, (top, bottom)
    pl.camera.azimuth = 90.0
    image = pl.screenshot().astype(int)
    top, bottom = _brightness_top_and_bottom(image)
    assert top > bottom + 40, (top, bottom)
    pl.close()


@pytest.mark.parametrize("inside", ["cube", "nothing"])
def test_what_a_closed_mirror_shuts_in_is_nothing_to_reflect(inside):
    """A red cube inside a mirror sphere is out of reach of every mirror ray from outside:
    drawn in the captures from the centre it showed in the reflection, and as "something
    else to reflect" it kept the studio away (PyVista's globe with a cube at its centre
    drew one white frame on a white background).  The picture is the empty sphere's."""
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    if inside == "cube":
        pl.add_mesh(
            pv.Cube(center=(0.3, 0, 0), x_length=0.4, y_length=0.4, z_length=0.4), color="red"
        )
    actor = pl.add_mesh(_sphere(), dynamic_reflection=True)
    _view(pl)
    image = pl.screenshot().astype(int)
    reflection = pl.reflections[actor]
    assert "studio" in reflection.reason, reflection.reason
    pl.close()
    empty = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    empty.add_mesh(_sphere(), dynamic_reflection=True)
    _view(empty)
    expected = empty.screenshot().astype(int)
    empty.close()
    np.testing.assert_array_equal(image, expected)


def test_a_prop_within_a_mirrors_bounds_but_outside_its_surface_is_reflected():
    """A closed peanut (its centre shut in, at its neck) with a ball beside the neck: the
    ball lies within the peanut's bounds but outside its surface, and stays something to
    reflect; a ball inside one blob does not."""
    grid = pv.ImageData(dimensions=(40, 30, 30), spacing=(0.1, 0.1, 0.1), origin=(-2, -1.5, -1.5))
    x, y, z = grid.points.T
    grid["f"] = sum(np.exp(-((x - c) ** 2 + y**2 + z**2) / 0.35) for c in (-0.8, 0.8))
    peanut = grid.contour([0.3], scalars="f")
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    beside = pl.add_mesh(pv.Sphere(radius=0.05, center=(0.0, 0.0, 0.75)), color="red")
    within = pl.add_mesh(pv.Sphere(radius=0.05, center=(0.8, 0.0, 0.0)), color="blue")
    actor = pl.add_mesh(peanut, dynamic_reflection=True)
    pl.camera_position = [(0, -6, 2), (0, 0, 0), (0, 0, 1)]
    pl.screenshot()
    checks = pl.reflections[actor].checks
    assert checks.centre_enclosed
    assert not checks.shuts_in(beside) and checks.shuts_in(within)
    pl.close()


@pytest.mark.parametrize(
    ("setup", "studio"),
    [
        ("scene", False),  # asked for the background: the background it is
        ("object", False),  # something else to reflect: no studio
        ("studio", True),  # asked for: also with objects about
    ],
)
def test_the_studio_only_where_asked_or_nothing_else_is_there(setup, studio):
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    option = {"scene": "scene", "studio": "studio"}.get(setup, "auto")
    if setup != "scene":
        pl.add_mesh(pv.Cube(center=(4, 0, 0)), color="red")
    actor = pl.add_mesh(_sphere(), dynamic_reflection={"environment": option})
    _view(pl)
    image = pl.screenshot().astype(int)
    reason = pl.reflections[actor].reason
    pl.close()
    assert ("studio" in reason) is studio
    if setup == "scene":
        inside = _mirror_pixels(image)
        assert (np.abs(image - image[2, 2]).max(axis=2)[inside] > 8).mean() < 0.01


def test_a_background_image_shows_in_the_mirror_top_above(tmp_path):
    path = tmp_path / "background.png"
    _two_colour_image(path)
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    pl.add_background_image(str(path))
    pl.add_mesh(pv.Cube(center=(0, 8, 0), x_length=0.1, y_length=0.1, z_length=0.1))
    actor = pl.add_mesh(_sphere(), dynamic_reflection={"method": "cubemap"})
    _view(pl)
    image = pl.screenshot().astype(int)
    reason = pl.reflections[actor].reason
    pl.close()
    assert "background image" in reason
    offset = int(0.8 * RADIUS_PX)
    assert np.abs(image[HALF - offset, HALF] - (200, 40, 40)).max() < 40, image[HALF - offset]
    assert np.abs(image[HALF + offset, HALF] - (40, 40, 200)).max() < 40


def _seen_directly(texture, direction, rotation=None):
    """The colour a skybox of ``texture`` shows at the centre of a view along ``direction``."""
    pl = pv.Plotter(off_screen=True, window_size=(64, 64))
    pl.add_actor(texture.to_skybox())
    if rotation is not None:
        pl.renderer.SetEnvironmentRotationMatrix(rotation)
    direction = np.asarray(direction, dtype=float)
    up = (0, 0, 1) if abs(direction[2]) < 0.9 * np.linalg.norm(direction) else (0, 1, 0)
    pl.camera_position = [(0, 0, 0), tuple(direction), up]
    colour = pl.screenshot()[32, 32].astype(int)
    pl.close()
    return colour


@pytest.mark.parametrize("source", ["gradient", "skybox"])
def test_a_flat_mirror_reflects_what_lies_behind_the_objects(source, cube_map):
    """Before, ``planar`` showed the bottom colour of a gradient: a skybox draws nothing
    under the mirrored view's oblique near plane."""
    eye = np.array([6.0, 0.0, 3.0])
    view = -eye / np.linalg.norm(eye)
    reflected = view * (1.0, 1.0, -1.0)  # the floor's reflection of the centre's view ray
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    if source == "gradient":
        top = np.array([135, 206, 235])
        pl.set_background("black", top="skyblue")
        # the dome's up is the camera's view-up, made orthogonal to the view
        up = np.array([0.0, 0.0, 1.0]) - view[2] * view
        expected = 0.5 * (1.0 + reflected @ (up / np.linalg.norm(up))) * top
    else:
        pl.add_actor(cube_map.to_skybox())
        expected = _seen_directly(cube_map, reflected)
    pl.add_mesh(pv.Cube(center=(0, 2.5, 0.5)), color="red")
    pl.add_mesh(pv.Plane(i_size=6, j_size=6), dynamic_reflection={"method": "planar"})
    pl.camera_position = [tuple(eye), (0, 0, 0), (0, 0, 1)]
    image = pl.screenshot().astype(int)
    pl.close()
    got = image[HALF, HALF]
    assert np.abs(got - expected).max() < 30, (got, expected)


def test_a_skybox_turned_by_the_environment_rotation_turns_in_the_mirror_too(cube_map):
    """The captures share the main renderer's environment rotation (they kept VTK's
    default and showed a turned skybox unturned)."""
    rotation = pv.vtkmatrix_from_array(
        np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
    )

    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    pl.add_actor(cube_map.to_skybox())
    pl.renderer.SetEnvironmentRotationMatrix(rotation)
    pl.add_mesh(_sphere(), dynamic_reflection={"method": "cubemap"})
    _view(pl)
    image = pl.screenshot().astype(int)
    pl.close()
    offset = int(0.8 * RADIUS_PX)
    for direction, (row, column) in {
        (0, 0, 1): (HALF - offset, HALF),
        (1, 0, 0): (HALF, HALF + offset),
    }.items():
        expected = _seen_directly(cube_map, direction, rotation)
        assert np.abs(image[row, column] - expected).max() < 60, (direction, image[row, column])


def test_a_pbr_actor_beside_the_mirror_is_lit_by_the_environment_texture_in_the_capture(
    cube_map,
):
    """The captures share the main renderer's image-based lighting (and its prefiltered
    textures): a VTK PBR metal beside the mirror showed black in the reflection."""
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    pl.set_environment_texture(cube_map)
    _cheap_ibl(pl)
    pl.add_mesh(pv.Sphere(center=(2.5, 0, 0)), pbr=True, metallic=1.0, roughness=0.1)
    actor = pl.add_mesh(_sphere(), dynamic_reflection={"method": "cubemap", "resolution": 64})
    _view(pl)
    pl.screenshot()
    atlas = pl.reflections[actor].images()["atlas"].astype(int)
    pl.close()
    # the environment has no dark colour: a dark texel is the PBR sphere left unlit
    assert np.count_nonzero(atlas.max(axis=2) < 40) < 0.002 * atlas[..., 0].size

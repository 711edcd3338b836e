"""The distance-corrected cube map against the true mirror (the ray-traced truth)."""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

from pvenvmap.diagnostics import quiet_accuracy_warnings
from pvenvmap.tools import regimes, scenes


@pytest.mark.parametrize(
    ("scene", "psnr", "wrong", "gain"),
    [
        # measured at 128-px faces in a 160-px window: cubemap / localized
        ("far", 29.5, 0.01, 8.5),  # 21.0 dB, 2.4% / 30.7 dB, 0.56%
        # near: 18.5 dB, 7.4% before the background and shell layers
        ("near", 23.5, 0.02, 8.5),  # 14.9 dB, 9.8% / 24.3 dB, 1.3%
        # concave: 14.6 dB, 7.9% before the rim bisection
        ("concave", 18.0, 0.045, 15.0),  # 3.0 dB, 84% / 19.2 dB, 2.8%
    ],
)
def test_localized_follows_each_ray_from_the_surface(scene, psnr, wrong, gain):
    plain = regimes.true_mirror_error(scene, "cubemap")
    localized = regimes.true_mirror_error(scene, "localized")
    assert localized["psnr"] >= psnr and localized["wrong_fraction"] <= wrong, localized
    assert localized["psnr"] >= plain["psnr"] + gain, (plain, localized)


def test_with_nothing_to_hit_the_lookup_falls_back_to_the_map_never_to_black(make_plotter):
    pl = make_plotter(window_size=(120, 120))
    pl.background_color = (0.2, 0.4, 0.6)
    # environment="scene": the background itself, not the studio an empty scene gets
    pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": "localized", "environment": "scene"})
    pl.camera_position = [(0, -3, 0), (0, 0, 0), (0, 0, 1)]
    image = pl.screenshot()
    np.testing.assert_allclose(
        image[50:70, 50:70].reshape(-1, 3).mean(axis=0), [51, 102, 153], atol=3
    )


def test_turning_the_camera_does_not_recapture(make_plotter, frame):
    pl = make_plotter(lighting="none")  # lights that follow the camera would change the scene
    pl.add_mesh(pv.Cube(center=(1.5, 0, 0)), color="red", lighting=False)
    options = {"method": "localized", "resolution": 64}  # "auto" follows the zoom
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection=options)
    frame(pl)
    reflection = pl.reflections[actor]
    assert not reflection.view_dependent and reflection.captures == 1
    pl.camera.azimuth = 40
    frame(pl)
    assert reflection.captures == 1
    assert set(reflection.images()) >= {"atlas", "distance"}


def test_only_objects_near_the_mirror_make_the_layers_behind_them(make_plotter, frame):
    """What a near object hides is captured (its far side, what lies behind); far scenes pay
    nothing for it."""
    pl = make_plotter(lighting="none")
    far_cube = pv.Cube(center=(8, 0, 0), x_length=4, y_length=4, z_length=4)
    pl.add_mesh(far_cube, color="red", lighting=False)
    actor = pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": "localized", "resolution": 64})
    frame(pl)
    reflection = pl.reflections[actor]
    assert "background" not in reflection.images()
    pl.add_mesh(pv.Plane(center=(0, 0, -1.1), i_size=4, j_size=4), color="gray", lighting=False)
    frame(pl)
    background = reflection.images()["background"]
    assert background.shape == (2 * 16, 3 * 16, 3)  # a quarter of the faces' edge
    # The floor is left out of it: the red cube still shows, and nothing grey does.
    grey = np.all(np.abs(background.astype(int) - 128) < 8, axis=-1)
    red = (background[..., 0] > 200) & (background[..., 1] < 60)
    assert red.any() and not grey.any()


def test_a_body_closed_around_its_centre_gets_no_layer_of_itself(make_plotter, frame):
    """From inside a closed body the self layer would hold only the inside of its walls, and
    rays from the outside would meet it falsely (speckles): a bowl gets the layer, a closed
    peanut whose centre is inside it does not."""
    grid = pv.ImageData(dimensions=(40, 30, 30), spacing=(0.1, 0.1, 0.1), origin=(-2, -1.5, -1.5))
    x, y, z = grid.points.T
    # two blobs joined by a thin neck, through which the centre passes
    grid["f"] = sum(np.exp(-((x - c) ** 2 + y**2 + z**2) / 0.35) for c in (-0.8, 0.8))
    peanut = grid.contour([0.3], scalars="f")
    bowl = pv.Sphere(radius=1.5, start_phi=70, end_phi=180).rotate_x(80)
    layers = {}
    for name, mesh in (("peanut", peanut), ("bowl", bowl)):
        pl = make_plotter(lighting="none")
        pl.add_mesh(pv.Cube(center=(6, 0, 0)), color="red", lighting=False)
        options = {"method": "localized", "resolution": 64}
        actor = pl.add_mesh(mesh, dynamic_reflection=options)
        image = frame(pl)
        reflection = pl.reflections[actor]
        assert reflection.checks.concave, name  # both see themselves by the shape check
        layers[name] = "self_normals" in reflection.images()
        assert image.std() > 5
    assert layers == {"peanut": False, "bowl": True}


def test_a_body_open_at_a_seam_is_still_closed_around_its_centre(make_plotter, frame):
    """PyVista's bundled airplane is open where its wings join the fuselage, and its centre
    lies inside the fuselage: one of the 14 axis and diagonal rays once cast from the
    centre left through that seam, the self layer was captured from inside, and the
    fuselage showed speckles of the floor where the sky belongs (the true mirror 14.8 dB,
    13% of pixels wrong, the cube map's 15.0 dB).  Rays spread over the sphere all meet the
    hull: no layer, and the default is closer to the true mirror than the cube map."""
    from pyvista import examples

    from pvenvmap.tools.measure import error_against_truth

    plane = examples.load_airplane()
    plane = plane.scale(4.0 / plane.length)
    plane = plane.translate(-np.asarray(plane.center))
    errors = {}
    for method in ("cubemap", True):
        pl = make_plotter(window_size=(300, 225), lighting="none")
        pl.set_background("white")
        pl.add_mesh(pv.Plane(center=(0, 0, -1), i_size=8, j_size=8), color="tan", lighting=False)
        pl.add_mesh(pv.Sphere(radius=0.5, center=(2, 0.5, 0)), color="red", lighting=False)
        pl.add_mesh(pv.Cube(center=(-1.5, -1.8, 0)), color="blue", lighting=False)
        pl.camera_position = [(3.0, -4.0, 2.5), (0, 0, 0), (0, 0, 1)]
        pl.camera.azimuth = 25
        if method is True:
            actor = pl.add_mesh(plane, dynamic_reflection=True)  # solves what it warns of
            image = frame(pl)
            reflection = pl.reflections[actor]
            assert reflection.method.name == "localized" and reflection.checks.centre_enclosed
            assert "self_normals" not in reflection.images()
            assert "self-reflections are not drawn" in reflection.reason
        else:
            with quiet_accuracy_warnings():  # concave, near objects: the baseline's failings
                pl.add_mesh(plane, dynamic_reflection={"method": method})
                image = frame(pl)
        errors[method], _ = error_against_truth(image / 255.0, pl, mode="surface")
    assert errors[True]["psnr"] >= errors["cubemap"]["psnr"] + 0.3, errors
    assert errors[True]["wrong_fraction"] <= errors["cubemap"]["wrong_fraction"], errors


def test_with_every_object_near_a_ray_hidden_behind_one_meets_the_background(make_plotter, frame):
    """A cone mirror over a near floor, near objects round it and none far: a ray that
    passes below the floor's edge is hidden from the centre by the floor.  It showed the
    floor (the occluder) where the true mirror shows the sky (19.0 dB, 4.2% wrong); the
    layer behind the near objects now holds the background alone, and the ray meets it
    unless it is inside a near object (24.0 dB, 1.9%)."""
    from pvenvmap.methods.localized_glsl import BACK_SKY
    from pvenvmap.tools.measure import error_against_truth

    cone = pv.Cone(resolution=60).triangulate().scale(1.5)
    pl = make_plotter(window_size=(300, 225), lighting="none")
    scenes.add_near_floor_scene(pl)
    actor = pl.add_mesh(cone, dynamic_reflection=True)
    image = frame(pl)
    error, _ = error_against_truth(image / 255.0, pl, mode="surface")
    method = pl.reflections[actor].method
    assert method.name == "localized" and method.back_layer == BACK_SKY
    assert error["psnr"] >= 22.0 and error["wrong_fraction"] <= 0.03, error


def test_a_ray_is_in_front_of_its_own_layer_only_where_the_layer_holds_a_surface(
    make_plotter, frame
):
    """A ray that started, or stepped, where the reflector's own layer holds nothing (past
    its silhouette as the centre sees it) counted as in front of the layer, and the next
    step that landed on the layer was a false self-reflection: PyVista's random hills over
    a near floor 16.9 dB, 3.9% wrong against the true mirror, now 19.9 dB, 2.5% (the bowl of
    the chart 18.67 -> 18.81 dB at 256 px)."""
    from pyvista import examples

    from pvenvmap.tools.measure import error_against_truth

    hills = examples.load_random_hills()
    hills = hills.scale(3.0 / hills.length)
    hills = hills.translate(-np.asarray(hills.center))
    pl = make_plotter(window_size=(300, 225), lighting="none")
    scenes.add_near_floor_scene(pl)
    actor = pl.add_mesh(hills, dynamic_reflection=True)
    image = frame(pl)
    assert pl.reflections[actor].method.self_layer
    error, _ = error_against_truth(image / 255.0, pl, mode="surface")
    assert error["psnr"] >= 19.0 and error["wrong_fraction"] <= 0.03, error


@pytest.mark.parametrize(
    ("scene", "psnr", "wrong"),
    [
        # the targets against the true mirror at 256-px faces; measured in the 256-px window:
        ("far", 30.0, 0.005),  # 32.78 dB, 0.38%
        ("near", 25.0, 0.03),  # 26.51 dB, 0.90%
        ("concave", 15.0, 0.30),  # 18.67 dB, 2.83%
    ],
)
def test_the_true_mirror_targets_at_256_px(scene, psnr, wrong):
    error = regimes.true_mirror_error(scene, "localized", resolution=256, window=256)
    assert error["psnr"] >= psnr and error["wrong_fraction"] <= wrong, error


@pytest.mark.parametrize("change", ["turned", "points scaled"])
def test_a_mirror_resized_without_a_recapture_searches_at_its_new_size(change):
    """Turned or resized about its centre, a mirror keeps its map (the centre did not
    move), but its search steps and start offset follow its size: they kept the size the
    map was made at (a sphere scaled by 1.2 through its points: 26 pixels of the floor's
    horizon in it differed from a fresh plotter's, by up to 179/255)."""

    def scene():
        pl = pv.Plotter(off_screen=True, window_size=(200, 150))
        pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
        pl.add_mesh(pv.Plane(center=(0, 0, -1.2), i_size=8, j_size=8), color="tan")
        mirror = pl.add_mesh(
            pv.Sphere(theta_resolution=40, phi_resolution=40),
            dynamic_reflection={"method": "localized"},
        )
        pl.camera_position = [(4, -4, 2.5), (0, 0, 0), (0, 0, 1)]
        return pl, mirror

    def apply(mirror):
        if change == "turned":
            mirror.orientation = (0, 30, 10)
        else:
            points = mirror.mapper.dataset.points
            points[:] = points * 1.2

    changed, expected, captures, _ = _changed_and_fresh(scene, apply)
    assert captures == 1  # the map is kept
    assert np.count_nonzero(np.abs(changed - expected).max(axis=-1) > 8) == 0


def _changed_and_fresh(scene, apply):
    """The picture after ``apply(mirror)`` on a plotter that drew a frame before it, a fresh
    plotter's with ``apply`` done before its first frame, and the first one's captures and
    whether it holds a layer of itself."""
    pl, mirror = scene()
    pl.screenshot()
    apply(mirror)
    pl.render()
    changed = pl.screenshot().astype(int)
    reflection = pl.reflections[mirror]
    captures, self_layer = reflection.captures, reflection.method.self_layer
    pl.close()
    fresh, mirror = scene()
    apply(mirror)
    expected = fresh.screenshot().astype(int)
    fresh.close()
    return changed, expected, captures, self_layer


def _bowl_scene():
    pl = pv.Plotter(off_screen=True, window_size=(200, 150))
    pl.add_mesh(pv.Cube(center=(2.5, 0, 0)), color="red")
    pl.add_mesh(pv.Plane(center=(0, 0, -1.2), i_size=8, j_size=8), color="tan")
    bowl = pv.Sphere(
        radius=1.0, start_phi=70, end_phi=180, theta_resolution=48, phi_resolution=48
    ).rotate_x(80)
    mirror = pl.add_mesh(bowl, dynamic_reflection={"method": "localized"})
    pl.camera_position = [(4, -4, 2.5), (0, 0, 0), (0, 0, 1)]
    return pl, mirror


def _squash(mirror):
    points = mirror.mapper.dataset.points
    points[:] = points * np.array([1.0, 1.0, 0.6])


def _widen(mirror):
    # across its plane of symmetry (its centroid stays): the map is kept, the layer of
    # itself must not be (a deforming bowl was 724-1,686 pixels off a fresh plotter's)
    points = mirror.mapper.dataset.points
    points[:] = points * np.array([1.3, 1.0, 1.0])


CHANGES = {
    "translucent": lambda mirror: setattr(mirror.prop, "opacity", 0.5),
    "flat": lambda mirror: mirror.prop.SetInterpolationToFlat(),
    "wireframe": lambda mirror: setattr(mirror.prop, "style", "wireframe"),
    "squashed about its centre": _squash,
    "widened across its plane of symmetry": _widen,
}


@pytest.mark.parametrize("change", list(CHANGES))
def test_a_concave_mirrors_layer_of_itself_is_what_a_fresh_plotter_makes(change):
    """The layer a concave mirror holds of itself is the same whatever came before: a
    translucent bowl's was drawn through the capture's translucent pass, its normals
    blended (3,103 pixels off, also in a fresh plotter); one turned flat, to wires, or
    squashed about its centre after its first frame kept the layer of the smooth, whole,
    unsquashed bowl (378, 1,434 pixels off: the map, whose centre did not move, is kept, and
    the layer was made only with it).  Squashed, its centroid moves and the map is made
    again; the picture is a fresh plotter's either way."""
    changed, expected, captures, self_layer = _changed_and_fresh(_bowl_scene, CHANGES[change])
    assert self_layer
    # a property changed keeps the map; squashed, the bowl's centroid moved: recaptured
    assert captures == (2 if change == "squashed about its centre" else 1)
    assert np.count_nonzero(np.abs(changed - expected).max(axis=-1) > 8) == 0


def test_a_translucent_concave_mirror_reflects_itself_as_the_opaque_one_does():
    """At opacity 0.5 the mirror is the opaque one's picture blended with what lies behind
    it: where the opaque bowl shows itself (its inside, reflected), so must the translucent
    one, 0.5 of it; its layer of itself was blended by VTK's translucent pass and showed
    little of it."""

    def pictures(opacity):
        pl, mirror = _bowl_scene()
        mirror.prop.opacity = opacity
        mirrored = pl.screenshot().astype(float)
        mirror.visibility = False
        pl.render()
        behind = pl.screenshot().astype(float)
        pl.close()
        return mirrored, behind

    opaque, behind = pictures(1.0)
    half, _ = pictures(0.5)
    inside = np.abs(opaque - behind).max(axis=-1) > 40  # where the bowl shows at all
    blended = 0.5 * opaque + 0.5 * behind
    error = np.abs(half - blended).max(axis=-1)[inside]
    # measured: mean 9.2/255, 5% of the pixels over 40 (VTK's order-independent blending
    # is not an exact half); before, 28.9 and 29%
    assert error.mean() < 15 and np.mean(error > 40) < 0.1, (error.mean(), np.mean(error > 40))


def _open_scene(pl, *, cube_at=(2.6, 0.0, -0.4)):
    """A mirror over a checker floor with objects round it under an open sky: most of the
    mirror's sky rays leave everything captured within a step or two."""
    pl.background_color = (0.53, 0.66, 0.82)
    floor = pv.Plane(center=(0, 0, -1.6), i_size=10, j_size=10, i_resolution=10, j_resolution=10)
    floor.cell_data["checker"] = (np.add.outer(np.arange(10), np.arange(10)) % 2).ravel()
    pl.add_mesh(
        floor, scalars="checker", cmap=["#303040", "#e8e8e8"], show_scalar_bar=False, lighting=False
    )
    cube = pl.add_mesh(pv.Cube(center=cube_at), color="tomato", lighting=False)
    pl.add_mesh(pv.Sphere(radius=0.6, center=(-0.4, -2.4, -0.6)), color="royalblue", lighting=False)
    mirror = pl.add_mesh(pv.Sphere(theta_resolution=96, phi_resolution=96), dynamic_reflection=True)
    pl.camera_position = [(2.5, -3.0, 1.6), (0.0, 0.0, -0.2), (0.0, 0.0, 1.0)]
    return mirror, cube


def _with_boxes_then_without(monkeypatch):
    """``True``, then ``False`` with every capture's props in one box that holds everything
    (the search as it was before the boxes)."""
    from pvenvmap.geometry import sizing

    yield True
    unbounded = np.array([[-1e6, 1e6] * 3])
    monkeypatch.setattr(sizing, "captured_boxes", lambda *args, **kwargs: unbounded)
    yield False


def _mirror_under_a_sky(pl):
    """A mirror sphere at the origin, what ``pl`` holds round it, under a sky colour."""
    pl.background_color = "skyblue"
    pl.add_mesh(pv.Sphere(theta_resolution=96, phi_resolution=96), dynamic_reflection=True)
    pl.camera_position = [(4, -3, 1), (0, 0, 0), (0, 0, 1)]


def test_rays_are_searched_only_while_inside_what_the_captures_hold(
    make_plotter, frame, monkeypatch
):
    """The boxes that hold the captured props bound each ray's search: a ray that meets
    none meets nothing and is not searched (the demo scene's sky: no step at all), and one
    that does is searched from where it enters the first (the demo scene's scripted orbit:
    the search 64 -> 45-56 ms).  Searched from its start instead (one unbounded box), most of
    the mirror is the same; the rays round a near object's reflection that showed its colour
    (its halo) and those whose steps began far from what they meet differ, and the true
    mirror agrees better with the boxes than without them.  A box too small, turned or
    stale cuts rays short: hundreds of pixels."""
    from pvenvmap.geometry import sizing
    from pvenvmap.tools.measure import error_against_truth

    images, errors = {}, {}
    for bounded in _with_boxes_then_without(monkeypatch):
        pl = make_plotter(window_size=(240, 180), lighting="none")
        mirror, _ = _open_scene(pl)
        images[bounded] = frame(pl)
        errors[bounded], truth = error_against_truth(images[bounded] / 255.0, pl, mode="surface")
        if bounded:
            method = pl.reflections[mirror].method
            boxes = np.reshape(method._boxes, (-1, 3, 2))
            texel = sizing.texel_angle(method.face_size, method.capture_scale(method.face_size))
            props = [a.GetBounds() for a in pl.renderer.actors.values() if a is not mirror]
            del method
    # the floor's, the cube's and the ball's own boxes about the mirror's centre, each
    # padded by two texels at its farthest corner, then empty slots
    own = np.reshape(props, (-1, 3, 2))
    corner = np.abs(own).max(axis=2)
    pad = 2 * texel * np.linalg.norm(corner, axis=1)
    np.testing.assert_allclose(boxes[:3], own + pad[:, None, None] * [-1, 1], atol=1e-4)
    assert np.all(boxes[3:, 0, 0] > boxes[3:, 0, 1])
    differ = np.abs(images[True].astype(int) - images[False].astype(int)).max(axis=-1) > 8
    assert differ.sum() <= 0.02 * truth.reflector.sum(), differ.sum()
    # measured: 21.89 dB, 3.0 % wrong against 21.75 dB, 3.2 %
    assert errors[True]["wrong_fraction"] <= errors[False]["wrong_fraction"] - 0.001, errors
    assert errors[True]["psnr"] >= errors[False]["psnr"] + 0.1, errors


def test_an_object_moved_out_of_the_last_captures_box_is_still_met(make_plotter, frame):
    """The boxes that bound the search are the last capture's: an object moved beyond the
    boxes of the capture before is in the next one's, as a fresh plotter shows it."""
    pl = make_plotter(window_size=(200, 150), lighting="none")
    _, cube = _open_scene(pl)
    frame(pl)
    cube.position = (-0.4, -0.5, 1.7)  # above every object: out of the box captured before
    moved = frame(pl)
    fresh = make_plotter(window_size=(200, 150), lighting="none")
    _open_scene(fresh, cube_at=(2.2, -0.5, 1.3))
    expected = frame(fresh)
    differ = np.abs(moved.astype(int) - expected.astype(int)).max(axis=-1) > 8
    # the cube is at the window's right edge, its reflection in the mirror left of it
    reflected = (expected[:, :160, 0] > 150) & (expected[:, :160, 1] < 120)
    assert reflected.sum() > 40, reflected.sum()
    assert differ.sum() <= 20, differ.sum()


def test_points_drawn_wide_are_met_wherever_the_capture_drew_them(make_plotter, frame, monkeypatch):
    """A point drawn as a 20-pixel sphere covers 10 texels round its centre in each face,
    beyond its data's bounds: its prop's box is padded by that (its primitive width), and
    the mirror shows the points as a search unbounded by boxes does (1,646 pixels of their
    reflection were cut off with the bounds alone)."""
    points = np.random.default_rng(0).uniform(-1, 1, (60, 3)) * [0.3, 1.5, 1.5] + [2.2, 0, 0]
    images = {}
    for bounded in _with_boxes_then_without(monkeypatch):
        pl = make_plotter(window_size=(300, 300), lighting="none")
        pl.add_points(points, color="red", point_size=20, render_points_as_spheres=True)
        _mirror_under_a_sky(pl)
        images[bounded] = frame(pl).astype(int)
    red = (images[False][..., 0] > 150) & (images[False][..., 2] < 100)
    assert red.sum() > 1500
    differ = np.abs(images[True] - images[False]).max(axis=-1) > 8
    assert differ.sum() <= 0.02 * red.sum(), differ.sum()


def test_a_prop_that_turns_to_each_camera_leaves_every_ray_searched_to_the_end(make_plotter, frame):
    """A follower (a label turned to whichever camera draws it) covers in each face what its
    bounds for the main camera do not say: its box holds everything."""
    import vtk

    from pvenvmap.methods.localized import UNBOUNDED

    pl = make_plotter(window_size=(160, 120), lighting="none")
    label = pv.Text3D("pv", depth=0.1).translate((2.0, 0.0, 0.0))
    follower = vtk.vtkFollower()
    follower.SetMapper(pl.add_mesh(label, color="red").GetMapper())
    follower.SetCamera(pl.camera)
    pl.renderer.AddActor(follower)
    mirror = pl.add_mesh(pv.Sphere(), dynamic_reflection=True)
    frame(pl)
    boxes = np.reshape(pl.reflections[mirror].method._boxes, (-1, 6))
    assert any(tuple(box) == UNBOUNDED for box in boxes)


def test_many_small_objects_round_a_mirror_are_met_as_without_boxes(
    make_plotter, frame, monkeypatch
):
    """115 cubes half a radius across round a mirror: a ray can step past one between two
    linear steps.  Searched on beyond the last box, as without boxes, it shows the scene's
    colour in its own direction; stopped at the last box it showed the layer behind the near
    objects instead (11.9 % of the pixels wrong against the true mirror, 7.7 % without
    boxes; 7.7 % now)."""
    from pvenvmap.tools.measure import error_against_truth

    rng = np.random.default_rng(1)
    centres = rng.uniform(-6, 6, (120, 3))
    centres = centres[np.linalg.norm(centres, axis=1) > 2.0]
    colours = rng.uniform(0, 1, (len(centres), 3))
    errors = {}
    for bounded in _with_boxes_then_without(monkeypatch):
        pl = make_plotter(window_size=(300, 300), lighting="none")
        for centre, colour in zip(centres, colours, strict=True):
            cube = pv.Cube(center=centre, x_length=0.5, y_length=0.5, z_length=0.5)
            pl.add_mesh(cube, color=colour, lighting=False)
        _mirror_under_a_sky(pl)
        with quiet_accuracy_warnings():
            errors[bounded], _ = error_against_truth(frame(pl) / 255.0, pl, mode="surface")
    assert errors[True]["wrong_fraction"] <= errors[False]["wrong_fraction"] + 0.002, errors
    assert errors[True]["psnr"] >= errors[False]["psnr"] - 0.1, errors

"""A flat mirror shows what a mirror shows: the scene's mirror image, rendered directly."""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv
from scipy import ndimage

from pvenvmap.geometry import mirror
from pvenvmap.truth import metrics

SIZE = (240, 180)
BACKGROUND = (0.1, 0.2, 0.3)
CAMERA = [(6.0, -7.0, 4.0), (0.0, 0.0, 0.5), (0.0, 0.0, 1.0)]


def objects():
    """Unlit objects above the plane z = 0 (in mirror frame), and one below it."""
    above = [
        (pv.Cube(center=(1.0, 0.5, 1.0), x_length=1.0, y_length=1.5, z_length=2.0), "red"),
        (pv.Sphere(radius=0.8, center=(-1.5, 1.0, 0.9)), "lime"),
        (pv.Cone(center=(0.5, -2.0, 1.2), direction=(0, 0, 1), height=2.0, radius=0.6), "blue"),
    ]
    below = [(pv.Sphere(radius=1.0, center=(0.0, 0.0, -1.6)), "yellow")]
    return above, below


def place(actor, matrix):
    actor.user_matrix = matrix
    return actor


def render(mirror_mesh, mirror_matrix, *, camera, make_plotter, reflect, mode):
    """``mode``: "mirror" (pvenvmap), "truth" (mirror image drawn directly), "mask"."""
    pl = make_plotter(window_size=SIZE)
    pl.background_color = BACKGROUND if mode != "mask" else (0, 0, 0)
    above, below = objects()
    for mesh, color in above:
        if mode == "mask":
            place(pl.add_mesh(mesh, color="black", lighting=False), mirror_matrix)
        else:
            place(pl.add_mesh(mesh, color=color, lighting=False), mirror_matrix)
            if mode == "truth":
                place(pl.add_mesh(mesh, color=color, lighting=False), reflect @ mirror_matrix)
    for mesh, color in below:
        if mode == "mirror":  # behind the mirror: must not leak into the reflection
            place(pl.add_mesh(mesh, color=color, lighting=False), mirror_matrix)
    if mode == "mirror":
        actor = pl.add_mesh(mirror_mesh, dynamic_reflection={"method": "planar"})
    else:
        actor = pl.add_mesh(mirror_mesh, color="white", lighting=False)
        if mode == "truth":
            actor.visibility = False
    place(actor, mirror_matrix)
    pl.camera_position = camera
    pl.reset_camera_clipping_range()
    pl.render()
    return pl, pl.screenshot()


MIRRORS = {
    "floor": (lambda: pv.Plane(i_size=9, j_size=9), np.eye(4)),
    "tilted-disc-with-hole": (
        lambda: pv.Disc(inner=1.2, outer=4.5, c_res=96),
        pv.core.utilities.transformations.axis_angle_rotation((1, 1, 0), 25.0)
        @ np.array([[1, 0, 0, 0.3], [0, 1, 0, -0.2], [0, 0, 1, -0.4], [0, 0, 0, 1.0]]),
    ),
}


@pytest.mark.parametrize("name", list(MIRRORS))
def test_planar_mirror_matches_the_mirror_image_rendered_directly(name, make_plotter):
    make_mesh, matrix = MIRRORS[name]
    normal = matrix[:3, :3] @ [0.0, 0.0, 1.0]
    reflect = mirror.reflection_matrix(matrix[:3, 3], normal)
    args = dict(camera=CAMERA, make_plotter=make_plotter, reflect=reflect)
    pl, shown = render(make_mesh(), matrix, mode="mirror", **args)
    _, truth = render(make_mesh(), matrix, mode="truth", **args)
    _, mask = render(make_mesh(), matrix, mode="mask", **args)
    mirror_pixels = ndimage.binary_erosion(mask.min(axis=2) > 250, iterations=2)
    assert mirror_pixels.sum() > 3000
    reflection = pl.reflections[pl.renderer.actors[list(pl.renderer.actors)[-1]]]
    assert reflection.method.name == "planar"
    a, b = shown[mirror_pixels] / 255.0, truth[mirror_pixels] / 255.0
    assert b.std() > 0.1  # the objects are in the mirror, not only sky
    psnr, wrong = metrics.psnr(a, b), metrics.wrong_fraction(a, b)
    assert psnr >= 35.0 and wrong <= 0.03, (psnr, wrong)


def test_seen_from_behind_the_mirror_shows_its_plain_surface(make_plotter):
    images = []
    for reflective in (True, False):
        pl = make_plotter(window_size=SIZE)
        pl.add_mesh(pv.Cube(center=(0, 0, 1.5)), color="red", lighting=False)
        options = {"method": "planar"} if reflective else False
        pl.add_mesh(pv.Plane(i_size=6, j_size=6), color="tan", dynamic_reflection=options)
        pl.camera_position = [(3.0, -4.0, -3.0), (0, 0, 0), (0, 0, 1)]
        pl.reset_camera_clipping_range()
        pl.render()
        images.append(pl.screenshot().astype(int))
    assert np.abs(images[0] - images[1]).max() <= 3


def test_planar_refuses_a_curved_mesh_and_names_the_way_out(make_plotter):
    pl = make_plotter()
    with pytest.raises(ValueError, match=r"needs a flat reflector.*method='auto'"):
        pl.add_mesh(pv.Sphere(), dynamic_reflection={"method": "planar"})
    assert len(pl.renderer.actors) == 0


def test_a_moving_camera_recaptures_and_a_still_one_does_not(make_plotter, frame):
    pl = make_plotter()
    pl.add_mesh(pv.Cube(center=(0, 0, 1.5)), color="red")
    actor = pl.add_mesh(pv.Plane(i_size=6, j_size=6), dynamic_reflection={"method": "planar"})
    pl.camera_position = CAMERA
    frame(pl)
    reflection = pl.reflections[actor]
    captures = reflection.captures
    assert captures == 1
    frame(pl)
    assert reflection.captures == captures
    pl.camera.position = (5.0, -7.5, 4.0)  # a translation alone changes a planar mirror
    frame(pl)
    assert reflection.captures == captures + 1
    assert "mirror_view" in reflection.images()

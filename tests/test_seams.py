"""No seam at cube-face borders; and the test finds one when the fix is off."""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

from pvenvmap import cube, raycast, rays, spheremap, vtkutil

SIZE = 200


def direction_sky(radius=40.0):
    """A sphere around the origin coloured by direction: rgb = (1 + d) / 2."""
    sky = pv.Sphere(radius=radius, theta_resolution=180, phi_resolution=180)
    d = sky.points / np.linalg.norm(sky.points, axis=1, keepdims=True)
    sky.point_data["rgb"] = ((0.5 + 0.5 * d) * 255).astype(np.uint8)
    return sky


def border_errors(seam_fix: bool, resolution: int = 32):
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE))
    pl.add_mesh(direction_sky(), scalars="rgb", rgb=True, lighting=False)
    reflector = pl.add_mesh(
        pv.Sphere(radius=1.0, theta_resolution=120, phi_resolution=120),
        dynamic_reflection={"resolution": resolution, "seam_fix": seam_fix},
    )
    pl.camera_position = [(1.0, 2.0, 3.5), (0, 0, 0), (0, 0, 1)]
    image = pl.screenshot().reshape(-1, 3) / 255.0
    composite, view = vtkutil.camera_matrices(pl.renderer)
    origins, dirs = rays.camera_rays(composite, SIZE, SIZE)
    surface = vtkutil.world_surface(reflector)
    hits = raycast.first_hits(
        raycast.make_mesh(surface.points, surface.regular_faces),
        origins,
        dirs,
        surface.point_data["Normals"],
    )
    pl.close()
    r = spheremap.reflect(dirs[hits.hit], hits.normals[hits.hit])
    error = np.abs(image[hits.hit] - (0.5 + 0.5 * r)).max(axis=1)
    # distance (in face texels) of each looked-up direction from a face border
    eye = r @ view[:3, :3].T
    ab = np.abs(np.stack([cube.face_coordinates(eye, f) for f in cube.face_frames()]))
    face = cube.face_of_direction(eye)
    ab = ab[face, np.arange(len(eye))]
    to_border = (1.0 - ab.max(axis=1)) * resolution / 2
    theta = spheremap.reflection_angle_degrees(eye)
    near_border = (to_border < 1.0) & (theta < 150)
    return error[near_border], error[(to_border > 3) & (theta < 150)]


@pytest.mark.parametrize("resolution", [32, 64])
def test_no_seam_with_fix_and_seam_without(resolution):
    border_fixed, interior_fixed = border_errors(True, resolution)
    border_broken, _ = border_errors(False, resolution)
    assert len(border_fixed) > 50
    # with the fix, face borders look like face interiors
    assert np.percentile(border_fixed, 99) < max(2.5 * np.percentile(interior_fixed, 99), 0.06)
    # without it, texels of the neighbouring atlas slot bleed in along the borders
    assert np.mean(border_broken > 0.15) > 5 * max(np.mean(border_fixed > 0.15), 0.002)

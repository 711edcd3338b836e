"""What a reflection should show, and how far a rendering is from it.

``reference``      a ray-traced truth of a PyVista scene (trimesh; Embree where installed)
``ray_mesh``       ray-mesh intersection with interpolated normals
``room``           the analytic prediction for a mirror in a coloured room
``direction_sky``  skies coloured by direction, to read back looked-up directions
``metrics``        error metrics over a reflector's pixels
"""

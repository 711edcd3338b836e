"""Pure numpy geometry: no VTK import (a test holds it to that).

``cube``         cube-face orientation (the seed's rotation chain) and the 2x3 atlas
``spheremap``    GL_SPHERE_MAP coordinates, reflection vectors and the disc mesh
``sizing``       face, map, mesh and proxy sizes, clipping ranges
``shape``        where a reflector's shape defeats an environment map
``camera_rays``  per-pixel camera rays and ray-box geometry
"""

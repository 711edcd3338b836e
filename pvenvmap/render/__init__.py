"""VTK and OpenGL plumbing: what the methods draw with.

``vtk_classes``     the VTK classes pvenvmap uses, from their own modules
``actor_data``        VTK data and cameras to numpy (matrices, surfaces, cell counts)
``framebuffers``    render targets, quad passes, GL state and errors
``cube_capture``    six face renderers filling the 2x3 atlas (stage 1)
``depth_maps``      a capture's depth buffer as the distances the search reads
``disc_remap``      the disc mesh rendered into a sphere map (stage 2)
``surface_shader``  the GLSL every shaded method builds on (stage 3)
``proxies``         decimated stand-ins for heavy actors in the capture
"""

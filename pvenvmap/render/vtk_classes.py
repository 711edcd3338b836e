"""The VTK classes pvenvmap uses, imported from their own modules.

``import vtk`` loads every VTK module (about half a second); this keeps
``import pvenvmap`` to what it needs.
"""

from vtkmodules.vtkCommonCore import (
    VTK_FLOAT,
    VTK_UNSIGNED_CHAR,
    VTK_UNSIGNED_INT,
    reference,
    vtkPoints,
)
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkCellLocator, vtkImageData, vtkPolyData
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkFiltersCore import vtkQuadricClustering, vtkTriangleFilter
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkRenderingCore import (
    VTK_FLAT,
    VTK_SCALAR_MODE_USE_CELL_DATA,
    VTK_SCALAR_MODE_USE_CELL_FIELD_DATA,
    VTK_SURFACE,
    vtkActor,
    vtkLight,
    vtkPolyDataMapper,
    vtkProp3D,
    vtkRenderer,
    vtkSkybox,
    vtkTexture,
)
from vtkmodules.vtkRenderingOpenGL2 import (
    vtkOpenGLFramebufferObject,
    vtkOpenGLRenderUtilities,
    vtkOpenGLTexture,
    vtkOpenGLVertexArrayObject,
    vtkTextureObject,
)

mutable = reference

__all__ = [
    "VTK_FLAT",
    "VTK_FLOAT",
    "VTK_SCALAR_MODE_USE_CELL_DATA",
    "VTK_SCALAR_MODE_USE_CELL_FIELD_DATA",
    "VTK_SURFACE",
    "VTK_UNSIGNED_CHAR",
    "VTK_UNSIGNED_INT",
    "mutable",
    "vtkActor",
    "vtkCellArray",
    "vtkCellLocator",
    "vtkDataSetSurfaceFilter",
    "vtkImageData",
    "vtkLight",
    "vtkMatrix4x4",
    "vtkOpenGLFramebufferObject",
    "vtkOpenGLRenderUtilities",
    "vtkOpenGLTexture",
    "vtkOpenGLVertexArrayObject",
    "vtkPoints",
    "vtkPolyData",
    "vtkPolyDataMapper",
    "vtkProp3D",
    "vtkQuadricClustering",
    "vtkRenderer",
    "vtkSkybox",
    "vtkTexture",
    "vtkTextureObject",
    "vtkTriangleFilter",
]

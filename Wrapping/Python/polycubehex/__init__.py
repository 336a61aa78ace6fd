"""PolycubeHex: closed triangle surface to all-hexahedral mesh, as VTK filters.

Importing the package gives every filter class, e.g. ``polycubehex.vtkCurveSkeleton``; they take and
produce ordinary ``vtkmodules`` data objects.
"""
from .PolycubeHexFilters import *  # noqa: F401,F403  (the wrapped VTK module)

__version__ = "0.1.0"
from . import io  # noqa: E402,F401
from .pipeline import mesh_surface  # noqa: E402,F401

set(classes
  vtkCurveSkeleton
  vtkGHBECVTPolycube
  vtkPolycubeHexMesher
  vtkPolycubeHexPipeline
  vtkSLOSegmentation)
set(private_headers
  vtkPolycubeHexParallel.h
  vtkPolycubeHexSurface.h)
set(private_sources
  vtkPolycubeHexParallel.cxx
  vtkPolycubeHexSurface.cxx)

vtk_module_add_module(PolycubeHex::Filters
  CLASSES ${classes}
  PRIVATE_HEADERS ${private_headers}
  SOURCES ${private_sources})
# The core is linked into this library; BUILD_INTERFACE keeps it out of the module's export set.
vtk_module_link(PolycubeHex::Filters PRIVATE "$<BUILD_INTERFACE:PolycubeHexCore>")

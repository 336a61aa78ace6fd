# One plugin bundling the PolycubeHex::Filters module (built here against ParaView's own VTK) and the
# server-manager XML of every filter.
paraview_add_plugin(PolycubeHex
  VERSION "${PROJECT_VERSION}"
  MODULES PolycubeHex::Filters
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  MODULE_ARGS TEST_DIRECTORY_NAME NONE
  # The compiled Qt help needs Qt5 development files; tooltips come from the XML <Documentation> anyway.
  XML_DOCUMENTATION OFF
  SERVER_MANAGER_XML
    CurveSkeleton.xml
    SLOSegmentation.xml
    GHBECVTPolycube.xml
    PolycubeHexMesher.xml
    PolycubeHexPipeline.xml)

cmake_minimum_required(VERSION 3.16)
# C as well as C++: ParaView's package configuration looks for MPI's C interface.
project(PolycubeHex VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# vtk_module_build makes static libraries otherwise.
set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)
include(CTest)

option(POLYCUBEHEX_BUILD_PARAVIEW_PLUGIN
  "Build the ParaView 5.11 plugin (its own build tree) instead of the VTK 9.1 module and Python package" OFF)
option(POLYCUBEHEX_WRAP_PYTHON "Build the Python package and command (and their tests) in the VTK tree" ON)
set(POLYCUBEHEX_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data")
set(POLYCUBEHEX_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
  CACHE PATH "Real test surfaces with published figures; tests that need them skip when absent")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spectra 1.0 CONFIG REQUIRED)
find_package(CGAL 5.5 REQUIRED)
include(CGAL_Eigen3_support)

add_subdirectory(Filters/Core)

if(POLYCUBEHEX_BUILD_PARAVIEW_PLUGIN)
  include(cmake/PolycubeHexFindParaView.cmake)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPlugin/paraview.plugin"
    PROVIDES_PLUGINS polycubehex_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS ${polycubehex_plugins}
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-5.11/plugins")
  set(POLYCUBEHEX_PLUGIN_DIR "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-5.11/plugins/PolycubeHex")
  if(BUILD_TESTING)
    add_subdirectory(Testing/ParaView)
  endif()
else()
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersGeneral FiltersGeometry FiltersModeling
    FiltersSources
    IOXML IOLegacy IOGeometry IOPLY InteractionStyle ParallelCore RenderingCore RenderingOpenGL2 TestingRendering
    Python WrappingPythonCore)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
  set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

  vtk_module_scan(
    MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
    REQUEST_MODULES PolycubeHex::Filters
    PROVIDES_MODULES polycubehex_modules
    ENABLE_TESTS OFF)
  vtk_module_build(MODULES ${polycubehex_modules} INSTALL_EXPORT PolycubeHex)
  # find_package(PolycubeHex) from this build tree: -DPolycubeHex_DIR=build/vtk/lib/cmake/PolycubeHex.
  configure_file(cmake/PolycubeHexConfig.cmake.in
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/PolycubeHex/PolycubeHexConfig.cmake" @ONLY)
  if(POLYCUBEHEX_WRAP_PYTHON)
    add_subdirectory(Wrapping)
  endif()
  if(BUILD_TESTING)
    add_subdirectory(Testing)
  endif()
endif()

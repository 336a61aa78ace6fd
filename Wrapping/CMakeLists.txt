# The `polycubehex` Python package: the wrapped filters next to vtkmodules, plus the package's own modules.
vtk_module_python_default_destination(polycubehex_python_destination)
vtk_module_wrap_python(
  MODULES ${polycubehex_modules}
  PYTHON_PACKAGE polycubehex
  MODULE_DESTINATION "${polycubehex_python_destination}"
  INSTALL_EXPORT PolycubeHexPython
  INSTALL_HEADERS OFF
  TARGET PolycubeHex::Python)

set(polycubehex_package_dir "${CMAKE_BINARY_DIR}/${polycubehex_python_destination}/polycubehex")
file(GLOB polycubehex_python_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Python/polycubehex/*.py")
foreach(file IN LISTS polycubehex_python_files)
  get_filename_component(name "${file}" NAME)
  configure_file("${file}" "${polycubehex_package_dir}/${name}" COPYONLY)
endforeach()
set(POLYCUBEHEX_PYTHON_DIR "${CMAKE_BINARY_DIR}/${polycubehex_python_destination}")
set(POLYCUBEHEX_PYTHON_DIR "${POLYCUBEHEX_PYTHON_DIR}" PARENT_SCOPE)

# build/vtk/bin/polycubehex: the command, run by Debian's interpreter (the one with VTK) on this package.
configure_file("${CMAKE_CURRENT_SOURCE_DIR}/polycubehex.in" "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/polycubehex"
  @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

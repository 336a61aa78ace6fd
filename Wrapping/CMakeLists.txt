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
set(POLYCUBEHEX_PYTHONPATH "${CMAKE_BINARY_DIR}/${polycubehex_python_destination}" PARENT_SCOPE)

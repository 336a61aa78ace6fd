# Finds ParaView 5.11 for the plugin build tree.
#
# Debian's paraview-dev package configuration stops with FATAL_ERROR unless python3-paraview is installed:
# its Python and tools target files check that paraview/modules/*.so, vtkmodules/*.so and pvpython exist,
# and the client-server wrapper needs the hierarchy files that only python3-paraview ships. python3-paraview
# conflicts with python3-vtk9 (which the VTK build tree needs), so instead of installing it we unpack it
# (setup.sh does `apt-get download python3-paraview` + `dpkg -x` into POLYCUBEHEX_PARAVIEW_PYTHON_ROOT) and
# configure against a patched copy of the configuration in this build tree. Nothing outside it changes.
set(POLYCUBEHEX_PARAVIEW_PYTHON_ROOT "" CACHE PATH
  "Root of an unpacked python3-paraview package (dpkg -x), used when python3-paraview is not installed")
set(_stock_config "/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11")

if(EXISTS "/usr/lib/python3/dist-packages/paraview/modules" OR NOT EXISTS "${_stock_config}")
  find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager RemotingClientServerStream)
  return()
endif()

set(_root "${POLYCUBEHEX_PARAVIEW_PYTHON_ROOT}")
if(NOT EXISTS "${_root}/usr/lib/x86_64-linux-gnu/vtk/hierarchy/ParaView")
  message(FATAL_ERROR
    "python3-paraview is not installed and POLYCUBEHEX_PARAVIEW_PYTHON_ROOT (\"${_root}\") does not hold an "
    "unpacked copy of it. Run ./setup.sh, or: apt-get download python3-paraview && "
    "dpkg -x python3-paraview_*.deb <dir>, then configure with -DPOLYCUBEHEX_PARAVIEW_PYTHON_ROOT=<dir>.")
endif()

set(_patched "${CMAKE_BINARY_DIR}/paraview-config/paraview-5.11")
file(REMOVE_RECURSE "${_patched}")
file(COPY "${_stock_config}/" DESTINATION "${_patched}")
file(GLOB_RECURSE _config_files "${_patched}/*.cmake")
foreach(_file IN LISTS _config_files)
  file(READ "${_file}" _text)
  set(_original "${_text}")
  # The copy must still point at the installed files: pin both import prefixes to /usr.
  string(REPLACE "if(_IMPORT_PREFIX STREQUAL \"/\")"
    "set(_IMPORT_PREFIX \"/usr\")\nif(_IMPORT_PREFIX STREQUAL \"/\")" _text "${_text}")
  string(REPLACE "if(_realCurr STREQUAL _realOrig)" "if(TRUE)" _text "${_text}")
  get_filename_component(_dir "${_file}" DIRECTORY)
  string(REPLACE "${_patched}" "${_stock_config}" _stock_dir "${_dir}")
  string(REPLACE "set(_vtk_module_import_prefix \"\${CMAKE_CURRENT_LIST_DIR}\")"
    "set(_vtk_module_import_prefix \"${_stock_dir}\")" _text "${_text}")
  # Python modules and wrapping hierarchies come from the unpacked python3-paraview.
  string(REPLACE "\${_IMPORT_PREFIX}/lib/python3/dist-packages" "${_root}/usr/lib/python3/dist-packages"
    _text "${_text}")
  string(REPLACE "\${_vtk_module_import_prefix}/lib/x86_64-linux-gnu/vtk/hierarchy"
    "${_root}/usr/lib/x86_64-linux-gnu/vtk/hierarchy" _text "${_text}")
  get_filename_component(_name "${_file}" NAME)
  if(_name MATCHES "^(ParaViewTools|ParaViewPython|VTKPython)-targets\\.cmake$")
    # pvpython and the Python modules are not needed to build a server-manager plugin.
    string(REPLACE "if(NOT EXISTS \"\${_cmake_file}\")" "if(FALSE)" _text "${_text}")
  endif()
  if(NOT _text STREQUAL _original)
    file(WRITE "${_file}" "${_text}")
  endif()
endforeach()

set(ParaView_DIR "${_patched}" CACHE PATH "Patched copy of ParaView's package configuration" FORCE)
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager RemotingClientServerStream)

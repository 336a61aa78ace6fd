# pvbatch tests of the plugin. pvbatch (package paraview) needs ParaView's own Python modules: from an
# installed python3-paraview, or from the unpacked copy in POLYCUBEHEX_PARAVIEW_PYTHON_ROOT.
find_program(POLYCUBEHEX_PVBATCH pvbatch REQUIRED)
set(python_path "")
if(POLYCUBEHEX_PARAVIEW_PYTHON_ROOT AND NOT EXISTS "/usr/lib/python3/dist-packages/paraview/modules")
  set(python_path "${POLYCUBEHEX_PARAVIEW_PYTHON_ROOT}/usr/lib/python3/dist-packages")
endif()
set(plugin "${POLYCUBEHEX_PLUGIN_DIR}/PolycubeHex.so")
set(temporary_dir "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${temporary_dir}")

add_test(NAME ParaView.TestCurveSkeletonPlugin
  COMMAND "${POLYCUBEHEX_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestCurveSkeletonPlugin.py"
    "${plugin}" "${POLYCUBEHEX_DATA_DIR}")
add_test(NAME ParaView.TestSLOSegmentationPlugin
  COMMAND "${POLYCUBEHEX_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestSLOSegmentationPlugin.py"
    "${plugin}" "${POLYCUBEHEX_DATA_DIR}")
add_test(NAME ParaView.TestGHBECVTPolycubePlugin
  COMMAND "${POLYCUBEHEX_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestGHBECVTPolycubePlugin.py"
    "${plugin}" "${POLYCUBEHEX_DATA_DIR}")
add_test(NAME ParaView.TestPolycubeHexMesherPlugin
  COMMAND "${POLYCUBEHEX_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPolycubeHexMesherPlugin.py"
    "${plugin}" "${POLYCUBEHEX_DATA_DIR}")
add_test(NAME ParaView.TestCurveSkeletonPluginImage
  COMMAND "${POLYCUBEHEX_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestCurveSkeletonPluginImage.py"
    "${plugin}" "${POLYCUBEHEX_DATA_DIR}" "${PROJECT_SOURCE_DIR}/Testing/Baseline/TestCurveSkeletonPluginImage.png"
    "${temporary_dir}")
set_tests_properties(ParaView.TestCurveSkeletonPlugin ParaView.TestSLOSegmentationPlugin ParaView.TestGHBECVTPolycubePlugin
  ParaView.TestPolycubeHexMesherPlugin ParaView.TestCurveSkeletonPluginImage PROPERTIES
  ENVIRONMENT "PYTHONPATH=${python_path}"
  # pvbatch prints Python exceptions but may still exit 0.
  FAIL_REGULAR_EXPRESSION "Traceback|AssertionError")
set_tests_properties(ParaView.TestCurveSkeletonPluginImage PROPERTIES LABELS rendering)

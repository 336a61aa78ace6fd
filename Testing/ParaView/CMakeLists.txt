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
add_test(NAME ParaView.TestSurfaceToHexMeshPlugin
  COMMAND "${POLYCUBEHEX_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestSurfaceToHexMeshPlugin.py"
    "${plugin}" "${POLYCUBEHEX_DATA_DIR}" "${PROJECT_SOURCE_DIR}/Testing/Baseline/TestSurfaceToHexMeshPlugin.png"
    "${temporary_dir}")
set_tests_properties(ParaView.TestCurveSkeletonPlugin ParaView.TestSLOSegmentationPlugin ParaView.TestGHBECVTPolycubePlugin
  ParaView.TestPolycubeHexMesherPlugin ParaView.TestCurveSkeletonPluginImage ParaView.TestSurfaceToHexMeshPlugin PROPERTIES
  ENVIRONMENT "PYTHONPATH=${python_path}"
  # pvbatch prints Python exceptions but may still exit 0.
  FAIL_REGULAR_EXPRESSION "Traceback|AssertionError")
set_tests_properties(ParaView.TestCurveSkeletonPluginImage ParaView.TestSurfaceToHexMeshPlugin PROPERTIES
  LABELS rendering)

# The Qt client itself, under the same X server: the plugin loads and the one-step filter runs in the GUI.
find_program(POLYCUBEHEX_PARAVIEW_GUI paraview)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
if(POLYCUBEHEX_PARAVIEW_GUI)
  add_test(NAME ParaView.TestSurfaceToHexMeshGUI
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestSurfaceToHexMeshGUI.py"
      "${POLYCUBEHEX_PARAVIEW_GUI}" "${plugin}" "${POLYCUBEHEX_DATA_DIR}" "${temporary_dir}")
  set_tests_properties(ParaView.TestSurfaceToHexMeshGUI PROPERTIES ENVIRONMENT "PYTHONPATH=${python_path}"
    LABELS rendering TIMEOUT 300 FAIL_REGULAR_EXPRESSION "Traceback|AssertionError")
endif()

# Parallel ParaView: the serial run writes its mesh's figures (a fixture), then two ranks of pvbatch with the surface
# read on rank 0 and distributed over the ranks, and a 2-rank pvserver with a pvpython client, must give that mesh
# bit for bit; no rank may log an error.
find_program(POLYCUBEHEX_MPIEXEC mpiexec)
find_program(POLYCUBEHEX_PVSERVER pvserver)
find_program(POLYCUBEHEX_PVPYTHON pvpython
  HINTS "${POLYCUBEHEX_PARAVIEW_PYTHON_ROOT}/usr/bin" NO_DEFAULT_PATH)
find_program(POLYCUBEHEX_PVPYTHON pvpython)
set(parallel_model "${POLYCUBEHEX_DATA_DIR}/l_block.vtp")
set(parallel_serial "${temporary_dir}/TestParallelPlugin_serial.json")
set(parallel_script "${CMAKE_CURRENT_SOURCE_DIR}/TestParallelPlugin.py")
add_test(NAME ParaView.TestParallelPluginSerial
  COMMAND "${POLYCUBEHEX_PVBATCH}" "${parallel_script}" "${plugin}" "${parallel_model}" "${parallel_serial}" serial)
set_tests_properties(ParaView.TestParallelPluginSerial PROPERTIES FIXTURES_SETUP parallel_serial)
# Open MPI refuses root without these; the tests run as root in CI.
set(mpi_environment "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
if(POLYCUBEHEX_MPIEXEC)
  foreach(mode IN ITEMS rank0 distributed)
    add_test(NAME ParaView.TestParallelPlugin_${mode}
      COMMAND "${POLYCUBEHEX_MPIEXEC}" -n 2 "${POLYCUBEHEX_PVBATCH}" "${parallel_script}" "${plugin}"
        "${parallel_model}" "${parallel_serial}" ${mode})
    set_tests_properties(ParaView.TestParallelPlugin_${mode} PROPERTIES FIXTURES_REQUIRED parallel_serial
      ENVIRONMENT "PYTHONPATH=${python_path};${mpi_environment}" TIMEOUT 300
      FAIL_REGULAR_EXPRESSION "Traceback|AssertionError|ERR\\||ERROR:")
  endforeach()
endif()
if(POLYCUBEHEX_MPIEXEC AND POLYCUBEHEX_PVSERVER AND POLYCUBEHEX_PVPYTHON)
  add_test(NAME ParaView.TestClientServerPlugin
    COMMAND "${POLYCUBEHEX_PVPYTHON}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestClientServerPlugin.py"
      "${plugin}" "${parallel_model}" "${parallel_serial}" "${POLYCUBEHEX_MPIEXEC}" "${POLYCUBEHEX_PVSERVER}")
  # pvpython puts the system's packages before PYTHONPATH; the script puts PYTHONPATH back in front. The client's
  # socket complains when the server is stopped at the end: only the checks count here.
  set_tests_properties(ParaView.TestClientServerPlugin PROPERTIES FIXTURES_REQUIRED parallel_serial
    ENVIRONMENT "PYTHONPATH=${python_path}:${CMAKE_CURRENT_SOURCE_DIR};${mpi_environment}" TIMEOUT 300
    FAIL_REGULAR_EXPRESSION "Traceback|AssertionError")
endif()
set_tests_properties(ParaView.TestParallelPluginSerial PROPERTIES ENVIRONMENT "PYTHONPATH=${python_path}"
  FAIL_REGULAR_EXPRESSION "Traceback|AssertionError|ERR\\||ERROR:")

# Filter tests against the system VTK: each program is one ctest test.
set(data_dir "${POLYCUBEHEX_DATA_DIR}")
set(baseline_dir "${PROJECT_SOURCE_DIR}/Testing/Baseline")
set(temporary_dir "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${temporary_dir}")

function(polycubehex_filter_test name)
  cmake_parse_arguments(arg "" "" "ARGS" ${ARGN})
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE PolycubeHex::Filters
    VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersExtraction VTK::FiltersGeneral
    VTK::FiltersGeometry VTK::FiltersModeling VTK::FiltersSources VTK::FiltersVerdict VTK::IOXML VTK::IOGeometry
    VTK::RenderingCore
    VTK::RenderingOpenGL2 VTK::InteractionStyle
    VTK::TestingRendering)
  vtk_module_autoinit(TARGETS ${name} MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
  add_test(NAME Filters.${name} COMMAND ${name} ${arg_ARGS})
  set_tests_properties(Filters.${name} PROPERTIES SKIP_RETURN_CODE 125)
endfunction()

polycubehex_filter_test(TestCurveSkeleton ARGS "${data_dir}")
polycubehex_filter_test(TestCurveSkeletonBadInput)
polycubehex_filter_test(TestFiltersBadInput ARGS "${data_dir}")
polycubehex_filter_test(TestPreSegmentationCAD)
polycubehex_filter_test(TestPolycubeHexPipeline ARGS "${data_dir}")
polycubehex_filter_test(TestCurveSkeletonSharedData ARGS "${POLYCUBEHEX_SHARED_DATA_DIR}")
polycubehex_filter_test(TestCurveSkeletonImage
  ARGS "${data_dir}" -V "${baseline_dir}/TestCurveSkeletonImage.png" -T "${temporary_dir}")
set_tests_properties(Filters.TestCurveSkeletonImage PROPERTIES LABELS rendering)

# The README's C++ usage, built as a separate project against this build tree.
add_test(NAME Filters.FindPackageConsumer
  COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/Consumer"
    "${CMAKE_CURRENT_BINARY_DIR}/Consumer" --build-generator "${CMAKE_GENERATOR}"
    --build-options "-DPolycubeHex_DIR=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/PolycubeHex"
      "-DVTK_DIR=${VTK_DIR}" -DCMAKE_BUILD_TYPE=Release
    --test-command consumer "${data_dir}/torus.vtp")
set_tests_properties(Filters.FindPackageConsumer PROPERTIES PASS_REGULAR_EXPRESSION " 1 cycles")

polycubehex_filter_test(TestSLOSegmentation ARGS "${data_dir}")
polycubehex_filter_test(TestSLOSegmentationImage
  ARGS "${data_dir}" -V "${baseline_dir}/TestSLOSegmentationImage.png" -T "${temporary_dir}")
set_tests_properties(Filters.TestSLOSegmentationImage PROPERTIES LABELS rendering)
polycubehex_filter_test(TestGHBECVTPolycube ARGS "${data_dir}")
polycubehex_filter_test(TestGHBECVTPolycubeSharedData ARGS "${POLYCUBEHEX_SHARED_DATA_DIR}")
polycubehex_filter_test(TestPolycubeHexMesher ARGS "${data_dir}")
polycubehex_filter_test(TestPolycubeHexMesherSharedData ARGS "${POLYCUBEHEX_SHARED_DATA_DIR}")
polycubehex_filter_test(TestPolycubeHexMesherImage
  ARGS "${data_dir}" -V "${baseline_dir}/TestPolycubeHexMesherImage.png" -T "${temporary_dir}")
set_tests_properties(Filters.TestPolycubeHexMesherImage PROPERTIES LABELS rendering)
polycubehex_filter_test(TestGHBECVTPolycubeImage
  ARGS "${data_dir}" -V "${baseline_dir}/TestGHBECVTPolycubeImage.png" -T "${temporary_dir}")
set_tests_properties(Filters.TestGHBECVTPolycubeImage PROPERTIES LABELS rendering)
polycubehex_filter_test(TestHexScaledJacobian)
target_link_libraries(TestHexScaledJacobian PRIVATE PolycubeHexCore)

# The longest filter tests (minutes here, tens of minutes under the sanitizers): CI's sanitizer run leaves them out
# (`./setup.sh asan quick`); `./setup.sh asan` runs them.
set_tests_properties(Filters.TestPolycubeHexMesher Filters.TestCurveSkeletonSharedData
  Filters.TestGHBECVTPolycubeSharedData Filters.TestPolycubeHexMesherSharedData PROPERTIES LABELS long)

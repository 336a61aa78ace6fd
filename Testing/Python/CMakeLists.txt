# Python tests, with Debian's interpreter (the one that has VTK) on the build tree's package.
foreach(test IN ITEMS TestCurveSkeleton TestSLOSegmentation TestGHBECVTPolycube TestPolycubeHexMesher TestBadInput TestFEFormats)
  add_test(NAME Python.${test}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
  set_tests_properties(Python.${test} PROPERTIES ENVIRONMENT
    "PYTHONPATH=${POLYCUBEHEX_PYTHON_DIR};POLYCUBEHEX_DATA_DIR=${POLYCUBEHEX_DATA_DIR};POLYCUBEHEX_SHARED_DATA_DIR=${POLYCUBEHEX_SHARED_DATA_DIR};POLYCUBEHEX_COMMAND=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/polycubehex")
endforeach()

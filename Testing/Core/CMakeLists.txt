# Unit tests of the VTK-free core: they link PolycubeHexCore only.
foreach(test IN ITEMS TestTriangleMesh TestSurfaceCheck TestSkeletonGraph TestSecondaryLaplacian TestBoundaryEnhancedCVT TestCubeAlignment TestLBFGS TestPolycubeUntangling TestPolycubeDeformation TestPolycubeQuantization TestHexMesh TestPolycube TestPolycubeLabeling TestSurfaceSmoothing TestSurfaceRefinement TestSymmetricSystem TestPolycubeArms TestBoundaryFitting)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE PolycubeHexCore)
  add_test(NAME Core.${test} COMMAND ${test})
endforeach()

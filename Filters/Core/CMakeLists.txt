# VTK-free algorithms on plain arrays and Eigen. Static and position independent: linked into the VTK
# module (and so into the ParaView plugin) and into the unit tests, never installed on its own.

# CGAL lives in this one file, compiled with CGAL's usage requirements (among them -frounding-math, which its
# interval arithmetic needs and which would keep the rest of the core from vectorizing); the core takes its
# object file and CGAL's libraries, not its compile flags.
add_library(PolycubeHexSkeleton OBJECT MeanCurvatureSkeleton.cxx)
set_target_properties(PolycubeHexSkeleton PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(PolycubeHexSkeleton PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PolycubeHexSkeleton PRIVATE Eigen3::Eigen CGAL::CGAL CGAL::Eigen3_support)
target_compile_options(PolycubeHexSkeleton PRIVATE -Wall -Wextra)
# GCC 12 warns about std::set internals instantiated by CGAL's edge collapse (-Wdangling-pointer): a false
# positive in library code, silenced for that one file.
set_source_files_properties(MeanCurvatureSkeleton.cxx PROPERTIES COMPILE_OPTIONS "-Wno-dangling-pointer")

add_library(PolycubeHexCore STATIC
  BoundaryEnhancedCVT.cxx
  CubeAlignment.cxx
  Curvature.cxx
  HexMesh.cxx
  HexMesher.cxx
  HexSmoothing.cxx
  HexUntangling.cxx
  KMedoids.cxx
  LabelSpace.cxx
  LBFGS.cxx
  ParametricMapping.cxx
  Pillowing.cxx
  Polycube.cxx
  PolycubeDeformation.cxx
  PolycubeGrid.cxx
  PolycubeLabeling.cxx
  PolycubeQuantization.cxx
  PolycubeUntangling.cxx
  SecondaryLaplacian.cxx
  SegmentConnectivity.cxx
  SLOSegmentation.cxx
  SkeletonFrames.cxx
  SkeletonGraph.cxx
  SpectralEmbedding.cxx
  SurfaceCheck.cxx
  SurfaceProjection.cxx
  SurfaceRefinement.cxx
  SurfaceSmoothing.cxx
  SymmetricSystem.cxx
  TriangleMesh.cxx)
set_target_properties(PolycubeHexCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(PolycubeHexCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
find_package(Threads REQUIRED) # Parallel.h
target_link_libraries(PolycubeHexCore PUBLIC Eigen3::Eigen PRIVATE Spectra::Spectra PolycubeHexSkeleton
  Threads::Threads)
target_compile_options(PolycubeHexCore PRIVATE -Wall -Wextra)
# The patch energy's kernel and L-BFGS's vector operations have AVX-512 and AVX2 clones (PolycubeUntangling.cxx,
# LBFGS.cxx). Without contraction into fused multiply-adds, which those instruction sets would allow, every clone
# gives the baseline's bits; without errno from sqrt (its arguments are never negative there), the kernel's loop
# vectorizes.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(PolycubeUntangling.cxx PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
  set_source_files_properties(LBFGS.cxx PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()

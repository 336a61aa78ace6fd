# VTK-free algorithms on plain arrays and Eigen. Static and position independent: linked into the VTK
# module (and so into the ParaView plugin) and into the unit tests, never installed on its own.

# CGAL lives in this one file, compiled with CGAL's usage requirements (among them -frounding-math, which its
# interval arithmetic needs and which would keep the rest of the core from vectorizing); the core takes its
# object file and CGAL's libraries, not its compile flags.
add_library(PolycubeHexSkeleton OBJECT Skeleton/MeanCurvatureSkeleton.cxx)
set_target_properties(PolycubeHexSkeleton PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(PolycubeHexSkeleton PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PolycubeHexSkeleton PRIVATE Eigen3::Eigen CGAL::CGAL CGAL::Eigen3_support)
target_compile_options(PolycubeHexSkeleton PRIVATE -Wall -Wextra)
# GCC 12 warns about std::set internals instantiated by CGAL's edge collapse (-Wdangling-pointer): a false
# positive in library code, silenced for that one file.
set_source_files_properties(Skeleton/MeanCurvatureSkeleton.cxx PROPERTIES COMPILE_OPTIONS "-Wno-dangling-pointer")

# One list per stage of the method (Filters/README.md); Common holds headers only.
set(mesh_sources
  Mesh/Curvature.cxx
  Mesh/SurfaceCheck.cxx
  Mesh/SurfaceRefinement.cxx
  Mesh/SurfaceSmoothing.cxx
  Mesh/TriangleLocator.cxx
  Mesh/TriangleMesh.cxx)
set(numerics_sources
  Numerics/LBFGS.cxx
  Numerics/SymmetricSystem.cxx)
set(skeleton_sources # and Skeleton/MeanCurvatureSkeleton.cxx, the CGAL object library above
  Skeleton/SkeletonFrames.cxx
  Skeleton/SkeletonGraph.cxx)
set(segmentation_sources
  Segmentation/BoundaryEnhancedCVT.cxx
  Segmentation/KMedoids.cxx
  Segmentation/SecondaryLaplacian.cxx
  Segmentation/SegmentConnectivity.cxx
  Segmentation/SLOSegmentation.cxx
  Segmentation/SpectralEmbedding.cxx)
set(polycube_sources
  Polycube/CubeAlignment.cxx
  Polycube/LabelSpace.cxx
  Polycube/PatchUntangling.cxx
  Polycube/PolycubeArms.cxx
  Polycube/Polycube.cxx
  Polycube/PolycubeDeformation.cxx
  Polycube/PolycubeLabeling.cxx
  Polycube/PolycubePass.cxx
  Polycube/PolycubeUntangling.cxx)
set(hex_sources
  Hex/BoundaryFitting.cxx
  Hex/HexMesh.cxx
  Hex/HexMesher.cxx
  Hex/HexSmoothing.cxx
  Hex/HexUntangling.cxx
  Hex/ParametricMapping.cxx
  Hex/Pillowing.cxx
  Hex/PolycubeGrid.cxx
  Hex/PolycubeQuantization.cxx
  Hex/SurfaceProjection.cxx)
add_library(PolycubeHexCore STATIC
  ${mesh_sources} ${numerics_sources} ${skeleton_sources} ${segmentation_sources} ${polycube_sources}
  ${hex_sources})
set_target_properties(PolycubeHexCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(PolycubeHexCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
find_package(Threads REQUIRED) # Parallel.h
target_link_libraries(PolycubeHexCore PUBLIC Eigen3::Eigen PRIVATE Spectra::Spectra PolycubeHexSkeleton
  Threads::Threads)
target_compile_options(PolycubeHexCore PRIVATE -Wall -Wextra)
# The patch energy's kernel, the star programs' vertex solves and L-BFGS's vector operations have AVX-512 and AVX2
# clones (Polycube/PatchUntangling.cxx, Polycube/PolycubeUntangling.cxx, Numerics/LBFGS.cxx). Without contraction
# into fused multiply-adds, which those instruction sets would allow, every clone gives the baseline's bits; without
# errno from sqrt (its arguments are never negative there), the kernel's loop vectorizes.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(Polycube/PatchUntangling.cxx Polycube/PolycubeUntangling.cxx
    PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
  set_source_files_properties(Numerics/LBFGS.cxx PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()

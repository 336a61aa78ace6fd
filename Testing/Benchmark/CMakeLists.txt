# Benchmarks: programs that print tables (README.md, "Benchmarks"); not tests.
add_executable(BenchmarkCurveSkeleton BenchmarkCurveSkeleton.cxx)
target_link_libraries(BenchmarkCurveSkeleton PRIVATE PolycubeHex::Filters PolycubeHexCore VTK::IOXML VTK::IOGeometry)
add_executable(BenchmarkSLOSegmentation BenchmarkSLOSegmentation.cxx)
target_link_libraries(BenchmarkSLOSegmentation PRIVATE PolycubeHex::Filters PolycubeHexCore
  VTK::IOXML VTK::IOGeometry VTK::FiltersCore VTK::FiltersModeling)
add_executable(BenchmarkPolycube BenchmarkPolycube.cxx)
target_link_libraries(BenchmarkPolycube PRIVATE PolycubeHex::Filters VTK::IOXML VTK::IOGeometry)
add_executable(BenchmarkHexMesher BenchmarkHexMesher.cxx)
target_link_libraries(BenchmarkHexMesher PRIVATE PolycubeHex::Filters VTK::IOXML VTK::IOGeometry)

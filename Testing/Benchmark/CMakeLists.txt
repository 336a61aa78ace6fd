# Benchmarks: programs that print tables (README.md, "Benchmarks"); not tests.
add_executable(BenchmarkCurveSkeleton BenchmarkCurveSkeleton.cxx)
target_link_libraries(BenchmarkCurveSkeleton PRIVATE PolycubeHex::Filters PolycubeHexCore VTK::IOXML VTK::IOGeometry)

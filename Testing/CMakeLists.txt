add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Benchmark)

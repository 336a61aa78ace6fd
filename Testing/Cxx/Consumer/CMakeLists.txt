# A project outside this tree that uses PolycubeHex as README.md says: find_package + one filter.
cmake_minimum_required(VERSION 3.16)
project(PolycubeHexConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(PolycubeHex REQUIRED)
find_package(VTK REQUIRED COMPONENTS IOXML)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE PolycubeHex::Filters VTK::IOXML)
vtk_module_autoinit(TARGETS consumer MODULES PolycubeHex::Filters VTK::IOXML)

# A VTK application outside the project, built against the installed VisionGraphVtk package.
cmake_minimum_required(VERSION 3.16)
project(vg_consumer LANGUAGES C CXX)
find_package(VisionGraphVtk REQUIRED)
add_executable(vg-consumer main.cpp)
target_link_libraries(vg-consumer PRIVATE VisionGraph::vgTrackerStyle)
vtk_module_autoinit(TARGETS vg-consumer MODULES ${VTK_LIBRARIES})

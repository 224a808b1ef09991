# vg_core: types shared by every tracker module (frames, clock). No DDS, no VTK.
add_library(vg_core INTERFACE)
target_include_directories(vg_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vg_core INTERFACE opencv_core)

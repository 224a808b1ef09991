# vg_core: types shared by every tracker module (frames, clock). No DDS, no VTK.
# vg_core_state: the tracking-state enum and the clock alone (no OpenCV), shared with the
# sample model (vg_record) and the DDS layer, so the device processors and the record use one
# enum without depending on each other, and the VTK plugin's package needs no OpenCV.
add_library(vg_core_state INTERFACE)
target_include_directories(vg_core_state INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_library(vg_core INTERFACE)
target_include_directories(vg_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vg_core INTERFACE vg_core_state opencv_core)

# vg_record: the sample model and its JSONL codec (DESIGN.md 6). No DDS, no VTK.
add_library(vg_record INTERFACE)
target_include_directories(vg_record INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

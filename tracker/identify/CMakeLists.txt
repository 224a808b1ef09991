# vg_identify: which blob is which LED of a 6-DOF pattern, and the trigger (thesis chapter 5).
# No DDS, no VTK.
find_package(yaml-cpp REQUIRED)

vg_add_library(vg_identify
  SOURCES
    src/identifier.cpp
    src/pattern.cpp
    src/quad_homography.cpp
    src/trigger_debouncer.cpp
  PUBLIC_LIBS vg_detect opencv_core
  PRIVATE_LIBS yaml-cpp)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/CMakeLists.txt)
  add_subdirectory(test)
endif()

vg_add_bench(vg_identify_bench SOURCES perf/identify_bench.cpp LIBS vg_identify opencv_imgproc opencv_calib3d)

# libFuzzer target of the 6-DOF device file (scripts/fuzz-smoke.sh, docs/reliability.md).
vg_add_fuzz(vg_pattern_fuzz SOURCES fuzz/pattern_fuzz.cpp LIBS vg_identify COVER vg_identify)

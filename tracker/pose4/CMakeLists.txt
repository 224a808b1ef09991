# vg_pose4: the 4-DOF mouse pose from two LED spots (thesis chapter 4). No DDS, no VTK.
find_package(yaml-cpp REQUIRED)

vg_add_library(vg_pose4
  SOURCES
    src/device_file.cpp
    src/fov.cpp
    src/pinhole_model.cpp
    src/pose4_estimator.cpp
    src/thesis_model.cpp
    src/tilt.cpp
  PUBLIC_LIBS vg_camera vg_detect opencv_core
  PRIVATE_LIBS opencv_calib3d yaml-cpp)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/CMakeLists.txt)
  add_subdirectory(test)
endif()

# libFuzzer target of the 4-DOF device file (scripts/fuzz-smoke.sh, docs/reliability.md).
vg_add_fuzz(vg_device4_fuzz SOURCES fuzz/device4_fuzz.cpp LIBS vg_pose4 COVER vg_pose4)

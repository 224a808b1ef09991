# vg_device: the per-device processing of one frame (4-DOF mouse, 6-DOF mouse, laser pointer)
# that the tracker publishes and the measurement protocol measures. Image and pose code only:
# no DDS, no graph, no VTK.
vg_add_library(vg_device
  SOURCES
    src/camera_source.cpp
    src/mouse4d_processor.cpp
    src/mouse6d_processor.cpp
    src/screen_corners.cpp
    src/laser_clicks.cpp
    src/laser_processor.cpp
  PUBLIC_LIBS vg_core vg_camera vg_detect vg_identify vg_pose4 vg_pose6 vg_filter opencv_core
              Eigen3::Eigen
  PRIVATE_LIBS opencv_imgproc opencv_calib3d)

if(VG_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/CMakeLists.txt)
  add_subdirectory(test)
endif()

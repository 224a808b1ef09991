# vg_capture: V4L2 capture behind a small device interface (real syscalls or a test fake).
vg_add_library(vg_capture
  SOURCES
    src/system_device_io.cpp
    src/capture_error.cpp
    src/pixel_format.cpp
    src/camera_controls.cpp
    src/v4l2_camera.cpp
    src/reconnecting_camera.cpp
    src/device_list.cpp
    src/v4l2_grabber.cpp
  PUBLIC_LIBS vg_core vg_graph opencv_core
  PRIVATE_LIBS vg_io opencv_imgproc opencv_imgcodecs)

if(VG_BUILD_TESTS)
  add_library(vg_capture_fake STATIC test/fake_v4l2_device.cpp)
  target_include_directories(vg_capture_fake PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(vg_capture_fake PUBLIC vg_capture opencv_imgcodecs)
  vg_set_warnings(vg_capture_fake)
  vg_add_gtest(vg_capture_test
    SOURCES
      test/pixel_format_test.cpp
      test/v4l2_camera_test.cpp
      test/reconnecting_camera_test.cpp
      test/device_list_test.cpp
    LIBS vg_capture_fake opencv_imgcodecs opencv_imgproc
    TIMEOUT 60)
  # The threaded part on its own, for the ThreadSanitizer run: the MJPEG tests above go
  # through OpenCV's imgcodecs, whose GDAL plugin reports a lock-order inversion of its own.
  vg_add_gtest(vg_capture_threads_test
    SOURCES test/v4l2_grabber_test.cpp
    LIBS vg_capture_fake
    LABELS tsan
    TIMEOUT 60)
endif()

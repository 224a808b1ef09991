# vg_camera: the one camera model (intrinsics, OpenCV distortion, image size, the thesis's
# FOV camera, projection and undistortion) and the camera file reader and writer. Its headers
# need OpenCV core and Eigen only; the Newton undistortion's fallback (cv::undistortPoints)
# uses calib3d and the file reader yaml-cpp, both private.
find_package(yaml-cpp REQUIRED)

vg_add_library(vg_camera
  SOURCES
    src/camera_model.cpp
    src/distortion_check.cpp
    src/camera_file.cpp
    src/rig_file.cpp
  PUBLIC_LIBS opencv_core Eigen3::Eigen
  PRIVATE_LIBS vg_core opencv_calib3d yaml-cpp)

if(VG_BUILD_TESTS)
  vg_add_gtest(vg_camera_test
    SOURCES
      test/camera_model_test.cpp
      test/camera_file_test.cpp
      test/rig_file_test.cpp
    LIBS vg_camera opencv_calib3d
    LABELS asan
    TIMEOUT 60)
endif()

# libFuzzer target of the camera file reader (scripts/fuzz-smoke.sh, docs/reliability.md).
vg_add_fuzz(vg_camera_file_fuzz SOURCES fuzz/camera_file_fuzz.cpp LIBS vg_camera COVER vg_camera)

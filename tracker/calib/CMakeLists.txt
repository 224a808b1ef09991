# vg_calib: OpenCV calibration (Zhang's method) from chessboard or circle-grid views, or from
# views of the 6-DOF LED pattern (self-calibration, pattern_views);
# vg-calibrate: the calibration command, writing the camera file (vg_camera).
vg_add_library(vg_calib
  SOURCES
    src/calibration_board.cpp
    src/calibrator.cpp
    src/pattern_views.cpp
    src/self_calibration.cpp
    src/extrinsics.cpp
    src/bundle_adjustment.cpp
  PUBLIC_LIBS vg_core vg_camera vg_identify opencv_core
  PRIVATE_LIBS vg_device opencv_calib3d opencv_imgproc)

# vg_capture is defined after this folder; CMake resolves the name at generate time.
if(TRUE)
  add_executable(vg-calibrate app/vg_calibrate.cpp app/from_record.cpp app/extrinsics_command.cpp)
  target_link_libraries(vg-calibrate PRIVATE vg_calib vg_capture vg_cli vg_io vg_graph vg_record
                                             CLI11::CLI11 opencv_imgcodecs opencv_imgproc
                                             opencv_calib3d)
  vg_set_warnings(vg-calibrate)
endif()

if(VG_BUILD_TESTS)
  add_library(vg_calib_board_renderer STATIC test/board_renderer.cpp)
  target_include_directories(vg_calib_board_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(vg_calib_board_renderer PUBLIC vg_calib opencv_calib3d opencv_imgproc)
  vg_set_warnings(vg_calib_board_renderer)
  vg_add_gtest(vg_calib_test
    SOURCES
      test/calibrator_test.cpp
      test/self_calibration_test.cpp
      test/zhang_data_test.cpp
      test/extrinsics_test.cpp
    LIBS vg_calib_board_renderer vg_device vg_synth vg_detect opencv_imgcodecs
    TIMEOUT 300)  # self-calibration renders 675 frames: 13 s of CPU
endif()

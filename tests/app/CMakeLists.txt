# End-to-end tests of the tracker commands (vg-tracker, vg-echo, vg-calibrate, vg-measure) as
# processes.
set(_vg_app_exes
  VG_TRACKER_EXE="$<TARGET_FILE:vg-tracker>"
  VG_ECHO_EXE="$<TARGET_FILE:vg-echo>"
  VG_CALIBRATE_EXE="$<TARGET_FILE:vg-calibrate>"
  VG_MEASURE_EXE="$<TARGET_FILE:vg-measure>"
  VG_SYNTH_EXE="$<TARGET_FILE:vg-synth>")

vg_add_gtest(vg_tracker_e2e_test
  SOURCES tracker_e2e_test.cpp
  LIBS vg_synth nlohmann_json::nlohmann_json
  TIMEOUT 120)
# About 50 s alone on this 2-core machine (80 processes of the tools), over 120 s beside the
# rest of the suite.
vg_add_gtest(vg_tracker_observation_e2e_test
  SOURCES observation_e2e_test.cpp
  LIBS vg_camera vg_identify nlohmann_json::nlohmann_json
  TIMEOUT 120)
vg_add_gtest(vg_rig_calibration_e2e_test
  SOURCES rig_calibration_e2e_test.cpp
  LIBS vg_camera
  TIMEOUT 300)
vg_add_gtest(vg_tracker_bad_input_test
  SOURCES bad_input_test.cpp
  TIMEOUT 400)
vg_add_gtest(vg_tracker_help_test
  SOURCES help_test.cpp
  TIMEOUT 30)
vg_add_gtest(vg_tracker_status_line_test
  SOURCES status_line_test.cpp
  LIBS vg_tracker_app
  TIMEOUT 30)
vg_add_gtest(vg_tracker_dds_e2e_test
  SOURCES dds_e2e_test.cpp
  LIBS nlohmann_json::nlohmann_json
  TIMEOUT 60)
vg_add_gtest(vg_tracker_preview_test
  SOURCES preview_test.cpp
  LIBS opencv_imgcodecs opencv_imgproc
  XVFB
  TIMEOUT 60)
vg_add_gtest(vg_calibrate_e2e_test
  SOURCES calibrate_e2e_test.cpp
  LIBS vg_calib_board_renderer opencv_imgcodecs
  TIMEOUT 60)
vg_add_gtest(vg_tracker_self_calibration_e2e_test
  SOURCES self_calibration_e2e_test.cpp
  LIBS vg_camera opencv_imgcodecs
  TIMEOUT 180)

if(VG_BUILD_TESTS)
  foreach(t vg_tracker_e2e_test vg_tracker_observation_e2e_test vg_rig_calibration_e2e_test
            vg_tracker_help_test
            vg_tracker_bad_input_test vg_tracker_dds_e2e_test vg_tracker_preview_test
            vg_calibrate_e2e_test vg_tracker_self_calibration_e2e_test)
    target_compile_definitions(${t} PRIVATE ${_vg_app_exes})
    add_dependencies(${t} vg-tracker vg-echo vg-calibrate vg-measure vg-synth)
  endforeach()
endif()

# run_tracker in-process on the FAKE V4L2 camera of the capture tests (no camera here).
vg_add_gtest(vg_tracker_camera_stall_test
  SOURCES camera_stall_test.cpp
  LIBS vg_tracker_app vg_capture_fake nlohmann_json::nlohmann_json
  TIMEOUT 60)

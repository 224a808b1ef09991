# Time per pose of the 6-DOF solvers next to OpenCV's solvePnP(IPPE) in the same run.
set(_vg_pose6_test_helpers ${CMAKE_CURRENT_SOURCE_DIR}/../../tracker/pose6/test)
vg_add_bench(vg_pose6_bench
  SOURCES pose6_bench.cpp ${_vg_pose6_test_helpers}/synthetic_views.cpp
  LIBS vg_pose6 vg_identify)
if(TARGET vg_pose6_bench)
  target_include_directories(vg_pose6_bench PRIVATE ${_vg_pose6_test_helpers})
endif()

# The 6-DOF rate goals (docs/pose6.md) on rendered frames: ours full frame and with ROI tracking
# against OpenCV's findContours + solvePnP(IPPE) pipeline, in the same run, with accuracy.
if(VG_BUILD_BENCH AND TARGET vg_device)
  add_executable(vg_pose6_rate_bench rate_bench.cpp)
  target_link_libraries(vg_pose6_rate_bench PRIVATE vg_device vg_synth vg_pose4 opencv_imgproc
                                                    opencv_calib3d)
  # The scenes it shares with the 6-DOF device tests.
  target_include_directories(vg_pose6_rate_bench
                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../tracker/device/test)
  vg_set_warnings(vg_pose6_rate_bench)
endif()

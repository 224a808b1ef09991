# Integration tests of the 6-DOF pose: real data (../shared/data/zhang) and the filter on
# pose sequences. The synthetic views helper is shared with tracker/pose6's unit tests.
set(_vg_pose6_test_helpers ${CMAKE_CURRENT_SOURCE_DIR}/../../tracker/pose6/test)

vg_add_gtest(vg_pose6_zhang_test
  SOURCES zhang_test.cpp zhang_data.cpp
  LIBS vg_pose6
  TIMEOUT 60)

# Jitter of a static device and lag in motion, raw and through the default One Euro filter.
vg_add_gtest(vg_pose6_filter_jitter_test
  SOURCES jitter_lag_test.cpp ${_vg_pose6_test_helpers}/synthetic_views.cpp
  LIBS vg_pose6 vg_identify vg_filter
  TIMEOUT 60)
target_include_directories(vg_pose6_filter_jitter_test PRIVATE ${_vg_pose6_test_helpers})

# The accuracy protocol (docs/design.md 7, thesis Table 5.1) on projected points: auto-calibrated
# against calibrated, on a k1 = -0.2 lens and on a perfect one.
vg_add_gtest(vg_pose6_protocol_test
  SOURCES protocol_test.cpp ${_vg_pose6_test_helpers}/synthetic_views.cpp
  LIBS vg_pose6 vg_identify
  TIMEOUT 60)
target_include_directories(vg_pose6_protocol_test PRIVATE ${_vg_pose6_test_helpers})

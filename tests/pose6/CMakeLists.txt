# Integration tests of the 6-DOF pose: real data (../shared/data/zhang) and the filter on
# pose sequences. The synthetic views helper is shared with tracker/pose6's unit tests.
set(_vg_pose6_test_helpers ${CMAKE_CURRENT_SOURCE_DIR}/../../tracker/pose6/test)

vg_add_gtest(vg_pose6_zhang_test
  SOURCES zhang_test.cpp zhang_data.cpp
  LIBS vg_pose6
  TIMEOUT 60)

# Time per pose of the 6-DOF solvers next to OpenCV's solvePnP(IPPE) in the same run.
set(_vg_pose6_test_helpers ${CMAKE_CURRENT_SOURCE_DIR}/../../tracker/pose6/test)
vg_add_bench(vg_pose6_bench
  SOURCES pose6_bench.cpp ${_vg_pose6_test_helpers}/synthetic_views.cpp
  LIBS vg_pose6)
if(TARGET vg_pose6_bench)
  target_include_directories(vg_pose6_bench PRIVATE ${_vg_pose6_test_helpers})
endif()

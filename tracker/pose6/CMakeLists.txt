# vg_pose6: 6-DOF planar pose mathematics (thesis chapter 5, section 2.5): homographies,
# focal auto-calibration, calibrated planar pose, rotation conventions. Eigen + OpenCV calib3d,
# depends on vg_core only (no detection, DDS or VTK).
vg_add_library(vg_pose6
  SOURCES
    src/homography.cpp
    src/point_set_checks.cpp
    src/rotation.cpp
    src/pose.cpp
    src/focal.cpp
    src/focal_estimator.cpp
    src/homography_pose.cpp
    src/autocal_pose_solver.cpp
    src/calibrated_pose_solver.cpp
    src/ippe.cpp
    src/pose_refinement.cpp
  PUBLIC_LIBS vg_core vg_camera Eigen3::Eigen opencv_core opencv_calib3d
  PRIVATE_LIBS nlohmann_json::nlohmann_json)

vg_add_gtest(vg_pose6_unit_test
  SOURCES
    test/homography_test.cpp
    test/rotation_test.cpp
    test/focal_test.cpp
    test/calibrated_pose_test.cpp
    test/autocal_pose_test.cpp
    test/robustness_test.cpp
    test/ippe_test.cpp
    test/synthetic_views.cpp
  LIBS vg_pose6 vg_identify
  TIMEOUT 60)

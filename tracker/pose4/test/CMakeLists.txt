vg_add_gtest(vg_pose4_test
  SOURCES pose4_models_test.cpp pose4_estimator_test.cpp fov_tilt_test.cpp
  LIBS vg_pose4 opencv_calib3d opencv_imgproc
  LABELS asan
  TIMEOUT 60)

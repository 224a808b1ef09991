vg_add_gtest(vg_identify_test
  SOURCES identifier_test.cpp pattern_test.cpp quad_homography_test.cpp trigger_debouncer_test.cpp
  LIBS vg_identify opencv_calib3d opencv_imgproc
  LABELS asan
  TIMEOUT 60)

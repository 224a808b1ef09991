# Detection against ground truth: the synthetic camera (accuracy) and Zhang's real images.
if(TARGET vg_synth)
  vg_add_gtest(vg_detect_accuracy_test
    SOURCES accuracy_test.cpp
    LIBS vg_detect vg_synth
    TIMEOUT 60)
endif()
vg_add_gtest(vg_detect_zhang_test
  SOURCES zhang_test.cpp
  LIBS vg_detect opencv_imgcodecs opencv_imgproc
  TIMEOUT 60)

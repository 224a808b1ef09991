vg_add_gtest(vg_detect_test
  SOURCES
    blob_detector_test.cpp
    red_blue_detector_test.cpp
    bad_input_test.cpp
    bit_plane_test.cpp
    fragments_test.cpp
    isa_test.cpp
    preprocess_test.cpp
    refine_test.cpp
    run_image_test.cpp
    windowed_centroid_test.cpp
  LIBS vg_detect opencv_imgproc
  LABELS asan
  TIMEOUT 60)

# The spot-profile fit (detect::fit_spot, used by the 6-DOF accuracy protocol).
vg_add_gtest(vg_detect_spot_fit_test
  SOURCES spot_fit_test.cpp
  LIBS vg_detect
  TIMEOUT 60)

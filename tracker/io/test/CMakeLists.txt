vg_add_gtest(vg_io_test
  SOURCES
    source_uri_test.cpp
    source_node_test.cpp
    source_registry_test.cpp
    file_grabbers_test.cpp
    image_header_test.cpp
    spots_grabber_test.cpp
    tsan_suppressions.cpp
  LIBS vg_io opencv_imgcodecs opencv_videoio opencv_imgproc
  LABELS tsan asan
  TIMEOUT 120)

# vg_vtk_input: the VTK-free half of the plugin: the listener -> render thread hand-over
# (latest-value slots, bounded trigger-edge queue), sample plausibility filter, device health
# (lost / resume), navigation motion shaping and dwell clicks. Its tests build without VTK
# (tests/vtk adds this folder when VG_BUILD_VTK is OFF) and run under ThreadSanitizer.
if(TARGET vg_vtk_input)
  return()
endif()
vg_add_library(vg_vtk_input
  SOURCES src/sample_filter.cpp src/input_queue.cpp src/device_health.cpp
          src/motion_shaping.cpp src/dwell_detector.cpp
  PUBLIC_LIBS vg_record Threads::Threads)

vg_add_gtest(vg_vtk_input_test
  SOURCES test/input_queue_test.cpp test/sample_filter_test.cpp test/device_health_test.cpp
          test/motion_shaping_test.cpp test/dwell_detector_test.cpp
  LIBS vg_vtk_input
  LABELS tsan
  TIMEOUT 60)

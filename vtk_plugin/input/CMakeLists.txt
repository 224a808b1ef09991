# vg_vtk_input: the VTK-free half of the plugin: the DDS listener thread (per-device "tracker
# gone" notices), the listener -> render thread hand-over (latest-value slots, bounded
# trigger-edge queue), sample plausibility filter, device health (lost / resume), navigation
# motion shaping and dwell clicks. Its tests build without VTK (tests/vtk adds this folder
# when VG_BUILD_VTK is OFF) and run under ThreadSanitizer.
if(TARGET vg_vtk_input)
  return()
endif()
vg_add_library(vg_vtk_input
  SOURCES src/sample_filter.cpp src/input_queue.cpp src/device_health.cpp
          src/motion_shaping.cpp src/dwell_detector.cpp src/tracker_listener.cpp
  PUBLIC_LIBS vg_record Threads::Threads
  PRIVATE_LIBS vg_dds)

vg_add_gtest(vg_vtk_input_test
  SOURCES test/input_queue_test.cpp test/sample_filter_test.cpp test/device_health_test.cpp
          test/motion_shaping_test.cpp test/dwell_detector_test.cpp
  LIBS vg_vtk_input
  LABELS tsan
  TIMEOUT 60)

# Two tracker processes (vg_dds_test_peer, built with the dds tests) and this listener on
# loopback DDS: killing one marks only its device gone.
if(TARGET vg_dds_test_peer)
  vg_add_gtest(vg_vtk_listener_test
    SOURCES test/tracker_listener_test.cpp
    LIBS vg_vtk_input vg_dds
    LABELS tsan
    TIMEOUT 60)
  if(TARGET vg_vtk_listener_test)
    add_dependencies(vg_vtk_listener_test vg_dds_test_peer)
    target_include_directories(vg_vtk_listener_test PRIVATE
      ${CMAKE_CURRENT_SOURCE_DIR}/../../dds/test)
    target_compile_definitions(vg_vtk_listener_test PRIVATE
      VG_DDS_PEER_PATH="$<TARGET_FILE:vg_dds_test_peer>")
  endif()
endif()

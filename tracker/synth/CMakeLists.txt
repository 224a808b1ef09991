# vg_synth: the synthetic camera (virtual measurement table and ground truth). No DDS, no VTK.
vg_add_library(vg_synth
  SOURCES
    src/frame_truth.cpp
    src/led_device.cpp
    src/motion.cpp
    src/pose.cpp
    src/projected_screen.cpp
    src/random.cpp
    src/rig.cpp
    src/scenes.cpp
    src/screen_painter.cpp
    src/sensor_noise.cpp
    src/signal_image.cpp
    src/spot_crb.cpp
    src/spot_renderer.cpp
    src/synthetic_camera.cpp
    src/image_effects.cpp
  PUBLIC_LIBS vg_core vg_camera opencv_core Eigen3::Eigen nlohmann_json::nlohmann_json
)

if(VG_BUILD_TESTS)
  vg_add_gtest(vg_synth_test
    SOURCES
      test/motion_test.cpp
      test/pose_test.cpp
      test/rig_test.cpp
      test/spot_crb_test.cpp
      test/spot_renderer_test.cpp
      test/synthetic_camera_test.cpp
      test/camera_effects_test.cpp
      test/camera_optics_test.cpp
    LIBS vg_synth opencv_imgproc opencv_calib3d
    TIMEOUT 60
  )
endif()

vg_add_bench(vg_synth_bench SOURCES perf/synth_bench.cpp LIBS vg_synth)

# vg-synth: the command line renderer.
add_executable(vg-synth app/vg_synth.cpp app/synth_options.cpp app/synth_output.cpp
  app/rig_output.cpp)
target_link_libraries(vg-synth PRIVATE vg_synth vg_cli CLI11::CLI11 opencv_imgcodecs)
vg_set_warnings(vg-synth)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../identify/CMakeLists.txt)
  target_link_libraries(vg-synth PRIVATE vg_identify)  # --device-file
  target_compile_definitions(vg-synth PRIVATE VG_SYNTH_HAS_IDENTIFY)
endif()

# vg_synth_source: the synthetic camera as a graph frame source ("synthetic:NAME"); separate so
# that the renderer itself has no graph dependency.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../io/CMakeLists.txt)
  vg_add_library(vg_synth_source
    SOURCES src/synthetic_camera_grabber.cpp
    PUBLIC_LIBS vg_synth vg_io vg_graph)
  if(VG_BUILD_TESTS)
    vg_add_gtest(vg_synth_source_test
      SOURCES test/synthetic_camera_grabber_test.cpp
      LIBS vg_synth_source
      LABELS tsan
      TIMEOUT 60)
  endif()
endif()

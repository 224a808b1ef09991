# vg-tracker (the tracker command: sources, device nodes, DDS/JSONL outputs, status, preview)
# and vg-echo (prints every sample it receives over DDS as JSONL).
find_package(yaml-cpp REQUIRED)

# The command line and config file of vg-tracker on their own, so that the config file's fuzz
# target links them without the whole tracker.
vg_add_library(vg_tracker_options
  SOURCES src/tracker_options.cpp
  PUBLIC_LIBS vg_core vg_filter
  PRIVATE_LIBS vg_cli vg_record yaml-cpp CLI11::CLI11)
target_include_directories(vg_tracker_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)

vg_add_library(vg_tracker_app
  SOURCES
    src/sources.cpp
    src/device_node.cpp
    src/mouse4d_node.cpp
    src/mouse6d_node.cpp
    src/self_calibration_node.cpp
    src/laser_node.cpp
    src/status_node.cpp
    src/status_line.cpp
    src/video_recorder.cpp
    src/tracker_outputs.cpp
    src/preview.cpp
    src/tracker_app.cpp
  PUBLIC_LIBS vg_tracker_options vg_device vg_core vg_graph vg_io vg_capture vg_camera vg_synth vg_synth_source vg_detect vg_identify vg_pose4
              vg_pose6 vg_filter vg_calib vg_publish vg_dds vg_record CLI11::CLI11 opencv_core
  PRIVATE_LIBS vg_cli yaml-cpp opencv_imgproc opencv_imgcodecs opencv_highgui opencv_calib3d)
target_include_directories(vg_tracker_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)

add_executable(vg-tracker src/vg_tracker_main.cpp)
target_link_libraries(vg-tracker PRIVATE vg_tracker_app)
vg_set_warnings(vg-tracker)

add_executable(vg-echo src/vg_echo_main.cpp)
target_link_libraries(vg-echo PRIVATE vg_cli vg_dds vg_record vg_core CLI11::CLI11 nlohmann_json::nlohmann_json)
vg_set_warnings(vg-echo)

vg_add_bench(vg_tracker_pipeline_bench SOURCES perf/pipeline_bench.cpp LIBS vg_tracker_app)

# libFuzzer target of the config file (scripts/fuzz-smoke.sh, docs/reliability.md).
vg_add_fuzz(vg_config_fuzz SOURCES fuzz/config_fuzz.cpp LIBS vg_tracker_options
  COVER vg_tracker_options)

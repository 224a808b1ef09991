# vg_protocol: the measurement protocol (docs/design.md 7, thesis 1.4) on the synthetic camera, and
# the vg-measure command. Drives vg_synth, runs vg_detect + vg_pose4 / vg_identify + vg_pose6.
# No DDS, no VTK.
vg_add_library(vg_protocol
  SOURCES
    src/mouse4d_protocol.cpp
    src/mouse4d_report.cpp
    src/laser_protocol.cpp
    src/laser_report.cpp
    src/mouse6d_protocol.cpp
    src/mouse6d_frames.cpp
    src/mouse6d_dynamics.cpp
    src/mouse6d_range.cpp
    src/mouse6d_dynamics_report.cpp
    src/robustness.cpp
    src/robustness_report.cpp
  PUBLIC_LIBS vg_device vg_pose4 vg_identify vg_pose6 vg_detect vg_synth vg_filter opencv_core
  PRIVATE_LIBS opencv_calib3d)

add_executable(vg-measure tools/vg_measure.cpp)
target_link_libraries(vg-measure PRIVATE vg_protocol vg_io vg_cli opencv_imgcodecs CLI11::CLI11)
vg_set_warnings(vg-measure)
# GCC 12 reports a false null dereference inside CLI11::detail::split (inlined std::string).
target_compile_options(vg-measure PRIVATE -Wno-null-dereference)
if(VG_BUILD_TESTS)
  # A bad command line exits 2 with CLI11's message (not CLI11's own codes 104-106).
  add_test(NAME vg_measure_bad_command_line
    COMMAND sh -c "\"$@\" 2>&1; echo \"exit status $?\"" sh $<TARGET_FILE:vg-measure>
            mouse4d --frames-per-point 0)
  set_tests_properties(vg_measure_bad_command_line PROPERTIES TIMEOUT 30
    PASS_REGULAR_EXPRESSION "--frames-per-point: Value 0 not in range 1 to 100.*exit status 2")
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/CMakeLists.txt)
  add_subdirectory(test)
endif()

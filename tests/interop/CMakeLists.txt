# The tools against DDS endpoints that are not the project's own: incompatible QoS named by
# vg-echo and vg-tracker (Cyclone peers with other QoS), and a Fast DDS program built from the
# project's IDL (docs/dds.md, "Other DDS vendors"; skipped when Fast DDS is not installed).
set(_vg_interop_exes
  VG_TRACKER_EXE="$<TARGET_FILE:vg-tracker>"
  VG_ECHO_EXE="$<TARGET_FILE:vg-echo>"
  VG_DDS_PEER_EXE="$<TARGET_FILE:vg_dds_test_peer>")

vg_add_gtest(vg_interop_qos_report_test
  SOURCES qos_report_test.cpp
  TIMEOUT 120)
vg_add_gtest(vg_fastdds_interop_test
  SOURCES fastdds_test.cpp
  TIMEOUT 120)
vg_add_gtest(vg_fastdds_ros2_test
  SOURCES ros2_fastdds_test.cpp
  LIBS vg_ros2
  TIMEOUT 120)
if(TARGET vg_fastdds_interop_test)
  foreach(t vg_interop_qos_report_test vg_fastdds_interop_test vg_fastdds_ros2_test)
    target_compile_definitions(${t} PRIVATE ${_vg_interop_exes})
    target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests/app ${CMAKE_SOURCE_DIR}/dds/test)
    add_dependencies(${t} vg-tracker vg-echo vg_dds_test_peer)
  endforeach()
  target_compile_definitions(vg_fastdds_ros2_test PRIVATE
    VG_ROS2_BRIDGE_EXE="$<TARGET_FILE:vg-ros2-bridge>")
  add_dependencies(vg_fastdds_ros2_test vg-ros2-bridge)
  # A run without Fast DDS says so and counts as skipped, not passed.
  set_tests_properties(vg_fastdds_interop_test vg_fastdds_ros2_test PROPERTIES
    SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  add_subdirectory(fastdds)
endif()

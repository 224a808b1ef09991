vg_add_gtest(vg_ros2_test
  SOURCES convert_test.cpp names_test.cpp wire_layout_test.cpp bridge_test.cpp cli_test.cpp
  LIBS vg_ros2 vg_dds
  TIMEOUT 60)
if(TARGET vg_ros2_test)
  target_include_directories(vg_ros2_test PRIVATE ${CMAKE_SOURCE_DIR}/dds/test
                                                  ${CMAKE_SOURCE_DIR}/tests/app)
  target_compile_definitions(vg_ros2_test PRIVATE
    VG_ROS2_BRIDGE_EXE="$<TARGET_FILE:vg-ros2-bridge>")
  add_dependencies(vg_ros2_test vg-ros2-bridge)
endif()

# idl/ros2/ against ROS 2's definitions, with Debian's python3-rosidl (rosidl_adapter,
# rosidl_parser), which Debian's own python3 imports (not a python3 of another install).
find_program(VG_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(VG_DEBIAN_PYTHON3)
  add_test(NAME vg_ros2_idl_check
    COMMAND ${VG_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_ros2_idl.py
            ${CMAKE_SOURCE_DIR}/idl/ros2)
  set_tests_properties(vg_ros2_idl_check PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
endif()

# ROS 2 shapes of the tracker's samples: the ROS 2 message types (idl/ros2/, compiled by idlc
# into vg_ros2_idl), the conversion from vg::record samples (vg_ros2) and vg-ros2-bridge,
# which republishes the vg/ topics as rt/vg/<device>/... (docs/dds.md, "ROS 2").
find_program(VG_IDLC idlc REQUIRED)
set(_ros2_idl_dir ${CMAKE_SOURCE_DIR}/idl/ros2)
set(_ros2_gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(_ros2_types
  builtin_interfaces/msg/Time
  std_msgs/msg/Header
  std_msgs/msg/Bool
  geometry_msgs/msg/Point
  geometry_msgs/msg/Quaternion
  geometry_msgs/msg/Pose
  geometry_msgs/msg/PoseStamped
  geometry_msgs/msg/PointStamped)
set(_ros2_sources "")
foreach(t IN LISTS _ros2_types)
  get_filename_component(_dir ${t} DIRECTORY)
  # One output folder per package: the generated headers include "pkg/msg/Type.h".
  add_custom_command(
    OUTPUT ${_ros2_gen}/${t}.c ${_ros2_gen}/${t}.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_ros2_gen}/${_dir}
    COMMAND ${VG_IDLC} -I ${_ros2_idl_dir} -o ${_ros2_gen}/${_dir} ${_ros2_idl_dir}/${t}.idl
    DEPENDS ${_ros2_idl_dir}/${t}.idl
    COMMENT "idlc idl/ros2/${t}.idl"
    VERBATIM)
  list(APPEND _ros2_sources ${_ros2_gen}/${t}.c)
endforeach()
add_library(vg_ros2_idl STATIC ${_ros2_sources})
target_include_directories(vg_ros2_idl SYSTEM PUBLIC ${_ros2_gen})
target_link_libraries(vg_ros2_idl PUBLIC CycloneDDS::ddsc)
set_target_properties(vg_ros2_idl PROPERTIES POSITION_INDEPENDENT_CODE ON LINKER_LANGUAGE C)

vg_add_library(vg_ros2
  SOURCES
    src/names.cpp
    src/convert.cpp
    src/ros_writer.cpp
    src/bridge.cpp
  PUBLIC_LIBS vg_ros2_idl vg_dds vg_record)

add_executable(vg-ros2-bridge app/vg_ros2_bridge_main.cpp)
target_link_libraries(vg-ros2-bridge PRIVATE vg_ros2 vg_cli vg_dds CLI11::CLI11)
vg_set_warnings(vg-ros2-bridge)

if(VG_BUILD_TESTS)
  add_subdirectory(test)
endif()

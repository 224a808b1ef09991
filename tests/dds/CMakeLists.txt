# Integration tests of the DDS tools, as separate processes.
vg_add_gtest(vg_dds_tools_test
  SOURCES dds_echo_tool_test.cpp
  LIBS vg_dds
  LABELS tsan
  TIMEOUT 60)
if(TARGET vg_dds_tools_test)
  add_dependencies(vg_dds_tools_test vg-dds-echo)
  target_include_directories(vg_dds_tools_test PRIVATE ${PROJECT_SOURCE_DIR}/dds/test)
  target_compile_definitions(vg_dds_tools_test PRIVATE
    VG_DDS_ECHO_PATH="$<TARGET_FILE:vg-dds-echo>")
endif()

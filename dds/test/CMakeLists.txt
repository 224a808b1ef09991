add_executable(vg_dds_test_peer dds_peer.cpp)
target_link_libraries(vg_dds_test_peer PRIVATE vg_dds vg_core)
vg_set_warnings(vg_dds_test_peer)

vg_add_gtest(vg_dds_test
  SOURCES typed_roundtrip_test.cpp qos_test.cpp convert_test.cpp config_test.cpp
          waitset_test.cpp sample_bus_test.cpp observation_test.cpp
  LIBS vg_dds vg_core
  LABELS tsan asan
  TIMEOUT 60)

vg_add_gtest(vg_dds_two_process_test
  SOURCES two_process_test.cpp
  LIBS vg_dds
  LABELS tsan
  TIMEOUT 60)
if(TARGET vg_dds_two_process_test)
  add_dependencies(vg_dds_two_process_test vg_dds_test_peer)
  target_compile_definitions(vg_dds_two_process_test PRIVATE
    VG_DDS_PEER_PATH="$<TARGET_FILE:vg_dds_test_peer>")
endif()

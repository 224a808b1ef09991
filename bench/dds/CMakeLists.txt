# A program that prints figures (not a test): one-way pose latency to another process through
# vg_dds next to ddsperf in the same run. Run it with bench/dds/run-latency.sh.
if(VG_BUILD_BENCH)
  add_executable(vg_dds_latency latency_main.cpp)
  target_link_libraries(vg_dds_latency PRIVATE vg_dds vg_core CLI11::CLI11)
  target_include_directories(vg_dds_latency PRIVATE ${PROJECT_SOURCE_DIR}/dds/test)
  target_compile_definitions(vg_dds_latency PRIVATE VG_DDS_CONFIG="${VG_DDS_CONFIG}")
  vg_set_warnings(vg_dds_latency)
endif()
# The latency tail of the whole path per hop (capture -> published -> received by another
# process), for one or more vg-tracker builds in alternating runs.
if(VG_BUILD_BENCH)
  add_executable(vg_latency_tail latency_tail_main.cpp)
  target_link_libraries(vg_latency_tail PRIVATE vg_cli vg_dds vg_core CLI11::CLI11)
  target_include_directories(vg_latency_tail PRIVATE ${PROJECT_SOURCE_DIR}/dds/test)
  vg_set_warnings(vg_latency_tail)
endif()

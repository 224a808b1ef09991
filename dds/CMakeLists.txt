# vg_dds: a small RAII layer over the Cyclone DDS C API, the topic QoS profiles, and the
# conversion between vg::record samples and the IDL types. No detection, no VTK.
vg_add_library(vg_dds
  SOURCES
    src/error.cpp
    src/participant.cpp
    src/qos.cpp
    src/status.cpp
    src/untyped_writer.cpp
    src/untyped_reader.cpp
    src/waitset.cpp
    src/convert.cpp
    src/sample_publisher.cpp
    src/sample_subscriber.cpp
  PUBLIC_LIBS vg_idl vg_record CycloneDDS::ddsc
  PRIVATE_LIBS vg_core)

if(VG_BUILD_TESTS)
  add_subdirectory(test)
endif()

# vg-dds-echo: prints what it receives as JSONL (the README's "subscriber printing samples").
add_executable(vg-dds-echo tools/dds_echo_main.cpp)
target_link_libraries(vg-dds-echo PRIVATE vg_dds CLI11::CLI11 Threads::Threads)
target_compile_definitions(vg-dds-echo PRIVATE VG_DDS_CONFIG="${VG_DDS_CONFIG}")
vg_set_warnings(vg-dds-echo)


# vg_dds: a small RAII layer over the Cyclone DDS C API, the topic QoS profiles, and the
# conversion between vg::record samples and the IDL types. No detection, no VTK.
vg_add_library(vg_dds
  SOURCES
    src/error.cpp
    src/participant.cpp
    src/qos.cpp
    src/qos_mismatch_log.cpp
    src/status.cpp
    src/untyped_writer.cpp
    src/untyped_reader.cpp
    src/waitset.cpp
    src/convert.cpp
    src/convert_observation.cpp
    src/sample_publisher.cpp
    src/sample_subscriber.cpp
    src/drain.cpp
  PUBLIC_LIBS vg_idl vg_record CycloneDDS::ddsc
  PRIVATE_LIBS vg_core_state)  # vg/core/clock.hpp; no OpenCV

if(VG_BUILD_TESTS)
  add_subdirectory(test)
endif()


# libFuzzer target of from_wire and validate on CDR bodies (scripts/fuzz-smoke.sh).
vg_add_fuzz(vg_dds_wire_fuzz SOURCES fuzz/wire_fuzz.cpp LIBS vg_dds vg_record COVER vg_dds)

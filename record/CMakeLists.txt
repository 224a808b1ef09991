# vg_record: the sample model, its validation and its JSONL codec (docs/design.md 6).
# No DDS, no VTK.
vg_add_library(vg_record
  SOURCES src/validate.cpp src/jsonl_codec.cpp src/observation_jsonl.cpp src/jsonl_writer.cpp
          src/jsonl_reader.cpp
  PUBLIC_LIBS vg_core_state nlohmann_json::nlohmann_json)
if(VG_BUILD_TESTS)
  add_subdirectory(test)
endif()

# libFuzzer target of the JSONL reader and codec (scripts/fuzz-smoke.sh, docs/reliability.md).
vg_add_fuzz(vg_jsonl_fuzz SOURCES fuzz/jsonl_fuzz.cpp LIBS vg_record COVER vg_record)

# vg_publish: the Vision Graph's outputs: a DDS writer node, an inline DDS writer and a JSONL
# recorder node, built on vg_graph's Writer and Buffer bases.
vg_add_library(vg_publish
  SOURCES src/dds_sample_output.cpp src/dds_writer_node.cpp src/inline_dds_writer.cpp
          src/jsonl_recorder_node.cpp
  PUBLIC_LIBS vg_graph vg_dds vg_record)
if(VG_BUILD_TESTS)
  add_subdirectory(test)
endif()

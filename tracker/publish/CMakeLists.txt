# vg_publish: the Vision Graph's output nodes: a DDS writer node and a JSONL recorder node,
# built on vg_graph's Writer base.
vg_add_library(vg_publish
  SOURCES src/dds_writer_node.cpp src/jsonl_recorder_node.cpp
  PUBLIC_LIBS vg_graph vg_dds vg_record)
if(VG_BUILD_TESTS)
  add_subdirectory(test)
endif()

# vg_graph: the Vision Graph library (thesis Annex A): typed active nodes (Grabber, Processor,
# Writer) on their own threads, passive buffers (QueueBuffer, QuickBuffer), Synchronizer,
# NodeManager. No DDS, VTK or image code here.
vg_add_library(vg_graph
  SOURCES
    src/active_node.cpp
    src/node.cpp
    src/node_manager.cpp
    src/node_timer.cpp
    src/stop_signals.cpp
    src/synchronizer.cpp
  PUBLIC_LIBS vg_core Threads::Threads)

if(VG_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/CMakeLists.txt)
  add_subdirectory(test)
endif()

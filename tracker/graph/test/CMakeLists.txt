# Helper process for signal_process_test (a graph stopped by kill(2) from outside).
add_executable(vg_graph_signal_child signal_child.cpp)
target_link_libraries(vg_graph_signal_child PRIVATE vg_graph)
vg_set_warnings(vg_graph_signal_child)

vg_add_gtest(vg_graph_test
  SOURCES
    queue_buffer_test.cpp
    quick_buffer_test.cpp
    synchronizer_test.cpp
    node_manager_test.cpp
    stop_signals_test.cpp
    signal_process_test.cpp
  LIBS vg_graph
  LABELS tsan
  TIMEOUT 120)
if(TARGET vg_graph_test)
  add_dependencies(vg_graph_test vg_graph_signal_child)
  target_compile_definitions(vg_graph_test PRIVATE
    VG_SIGNAL_CHILD="$<TARGET_FILE:vg_graph_signal_child>")
endif()

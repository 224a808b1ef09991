vg_add_gtest(vg_graph_test
  SOURCES
    queue_buffer_test.cpp
    quick_buffer_test.cpp
    synchronizer_test.cpp
    node_manager_test.cpp
    stop_signals_test.cpp
  LIBS vg_graph
  LABELS tsan
  TIMEOUT 120)

vg_add_gtest(vg_publish_test
  SOURCES publish_nodes_test.cpp
  LIBS vg_publish
  LABELS tsan
  TIMEOUT 60)

# vg_filter: swappable pose filters (opentrack style): none, and the One Euro filter
# (Casiez, Roussel, Vogel, CHI 2012) on position and on orientation on the rotation manifold,
# with optional constant-velocity prediction. Eigen + vg_core only.
vg_add_library(vg_filter
  SOURCES
    src/one_euro_rotation_filter.cpp
    src/one_euro_pose_filter.cpp
    src/none_pose_filter.cpp
    src/pose_filter_factory.cpp
  PUBLIC_LIBS vg_core Eigen3::Eigen)

vg_add_gtest(vg_filter_unit_test
  SOURCES
    test/one_euro_filter_test.cpp
    test/one_euro_rotation_filter_test.cpp
    test/pose_filter_test.cpp
  LIBS vg_filter
  TIMEOUT 60)

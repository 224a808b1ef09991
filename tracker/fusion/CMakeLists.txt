# vg_fusion: one 6-DOF device pose from several cameras' observations (the rig's camera poses
# fixed): the sigma-weighted multi-view solve and the time alignment of unsynchronised cameras.
# No DDS, no VTK, no files (docs/fusion.md). vg-fuse, the DDS node around it, is in app/.
vg_add_library(vg_fusion
  SOURCES
    src/multi_view_solver.cpp
    src/fuser.cpp
  PUBLIC_LIBS vg_camera Eigen3::Eigen)

if(VG_BUILD_TESTS)
  vg_add_gtest(vg_fusion_test
    SOURCES
      test/multi_view_solver_test.cpp
      test/fuser_test.cpp
    LIBS vg_fusion vg_synth
    LABELS asan
    TIMEOUT 60)
endif()

add_executable(vg-fuse app/vg_fuse_main.cpp app/fuse_node.cpp app/convert.cpp)
target_include_directories(vg-fuse PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../app/src)
target_link_libraries(vg-fuse PRIVATE vg_fusion vg_camera vg_pose6 vg_dds vg_record vg_cli vg_core
                                      CLI11::CLI11)
vg_set_warnings(vg-fuse)

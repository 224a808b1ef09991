# End-to-end tests of vg-fuse (tracker/fusion) with vg-synth's rig and vg-tracker as processes.
vg_add_gtest(vg_fusion_accuracy_e2e_test
  SOURCES fusion_accuracy_e2e_test.cpp
  LIBS vg_camera nlohmann_json::nlohmann_json
  TIMEOUT 300)
vg_add_gtest(vg_fusion_dds_e2e_test
  SOURCES fusion_dds_e2e_test.cpp
  LIBS Eigen3::Eigen nlohmann_json::nlohmann_json
  TIMEOUT 60)
vg_add_gtest(vg_fusion_occlusion_e2e_test
  SOURCES fusion_occlusion_e2e_test.cpp
  LIBS Eigen3::Eigen nlohmann_json::nlohmann_json
  TIMEOUT 300)
vg_add_gtest(vg_fusion_live_e2e_test
  SOURCES fusion_live_e2e_test.cpp
  LIBS vg_synth vg_camera nlohmann_json::nlohmann_json
  TIMEOUT 60)
vg_add_gtest(vg_fusion_bad_input_test
  SOURCES fusion_bad_input_test.cpp
  TIMEOUT 60)

if(VG_BUILD_TESTS)
  foreach(t vg_fusion_accuracy_e2e_test vg_fusion_dds_e2e_test vg_fusion_occlusion_e2e_test
            vg_fusion_live_e2e_test vg_fusion_bad_input_test)
    target_compile_definitions(${t} PRIVATE VG_TRACKER_EXE="$<TARGET_FILE:vg-tracker>"
                                            VG_SYNTH_EXE="$<TARGET_FILE:vg-synth>"
                                            VG_FUSE_EXE="$<TARGET_FILE:vg-fuse>"
                                            VG_ECHO_EXE="$<TARGET_FILE:vg-echo>")
    add_dependencies(${t} vg-tracker vg-synth vg-fuse vg-echo)
  endforeach()
endif()

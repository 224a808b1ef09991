# End-to-end tests of the vg-synth command (the library's unit tests are in tracker/synth/test).
if(TARGET vg-synth)
  vg_add_gtest(vg_synth_cli_test
    SOURCES vg_synth_cli_test.cpp
    LIBS vg_synth nlohmann_json::nlohmann_json opencv_imgcodecs
    TIMEOUT 60)
  if(TARGET vg_synth_cli_test)
    add_dependencies(vg_synth_cli_test vg-synth)
    target_compile_definitions(vg_synth_cli_test PRIVATE VG_SYNTH_EXE="$<TARGET_FILE:vg-synth>")
  endif()
endif()

# vg_cli: what every command-line tool shares: the output check (an existing output is replaced
# only with --overwrite, an output is never one of the run's inputs) and Ctrl-C / SIGTERM.
# The C++ standard library only: no OpenCV, no DDS, no VTK.
vg_add_library(vg_cli
  SOURCES
    src/output_paths.cpp
    src/interrupt.cpp)

if(VG_BUILD_TESTS)
  vg_add_gtest(vg_cli_test
    SOURCES test/output_paths_test.cpp test/interrupt_test.cpp
    LIBS vg_cli
    TIMEOUT 30)
endif()

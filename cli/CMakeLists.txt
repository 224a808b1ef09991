# vg_cli: what every command-line tool shares: the output check (an existing output is replaced
# only with --overwrite, an output is never one of the run's inputs), Ctrl-C / SIGTERM and the
# command line's exit codes. The C++ standard library and CLI11 only: no OpenCV, no DDS, no VTK.
vg_add_library(vg_cli
  SOURCES
    src/output_paths.cpp
    src/interrupt.cpp
    src/parse.cpp
  PUBLIC_LIBS CLI11::CLI11)

if(VG_BUILD_TESTS)
  vg_add_gtest(vg_cli_test
    SOURCES test/output_paths_test.cpp test/interrupt_test.cpp test/parse_test.cpp
    LIBS vg_cli
    TIMEOUT 30)
endif()

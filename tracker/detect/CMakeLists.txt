# vg_detect: preprocessing, target detectors (Red-Blue scanline, connected components) and the
# sub-pixel refinements of their centres: weighted centroids, the windowed centroid, the spot
# fit (thesis chapter 3). Image code only: OpenCV and vg_core, no DDS, no VTK.
vg_add_library(vg_detect
  SOURCES
    src/bit_plane.cpp
    src/blob_detector.cpp
    src/components.cpp
    src/detector.cpp
    src/fragments.cpp
    src/input.cpp
    src/preprocess.cpp
    src/red_blue_detector.cpp
    src/refine.cpp
    src/run_image.cpp
    src/spot_fit.cpp
    src/windowed_centroid.cpp
  PUBLIC_LIBS vg_core opencv_core
  PRIVATE_LIBS opencv_imgproc)
# The row scan (SSE2 baseline, AVX2, AVX-512BW) and the refinement sums (SSE2, AVX-512BW)
# are chosen at run time (run_scan.hpp); only these ISA files get the wider instruction sets.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(vg_detect PRIVATE src/run_image_avx2.cpp src/run_image_avx512.cpp
                                   src/refine_avx512.cpp src/bit_plane_labels_avx512.cpp)
  set_source_files_properties(src/run_image_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(src/run_image_avx512.cpp src/refine_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512bw")
  set_source_files_properties(src/bit_plane_labels_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512cd;-mavx512vpopcntdq;-mbmi;-mbmi2;-mlzcnt")
  target_compile_definitions(vg_detect PRIVATE VG_DETECT_X86)
endif()

if(VG_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(VG_BUILD_BENCH)
  add_subdirectory(perf)
endif()

# libFuzzer target (scripts/fuzz-smoke.sh, docs/reliability.md), with the detectors' own
# coverage.
vg_add_fuzz(vg_detect_fuzz SOURCES fuzz/detect_fuzz.cpp LIBS vg_detect opencv_core COVER vg_detect)

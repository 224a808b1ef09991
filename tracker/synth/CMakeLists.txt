# vg_synth: the synthetic camera (virtual measurement table and ground truth). No DDS, no VTK.
vg_add_library(vg_synth
  SOURCES
    src/random.cpp
    src/signal_image.cpp
    src/spot_renderer.cpp
  PUBLIC_LIBS vg_core opencv_core Eigen3::Eigen
)

if(VG_BUILD_TESTS)
  vg_add_gtest(vg_synth_test
    SOURCES
      test/spot_renderer_test.cpp
    LIBS vg_synth opencv_imgproc
    TIMEOUT 60
  )
endif()

# vg_io: frame sources as Vision Graph grabbers (video file, image sequence, synthetic spots)
# and the --source URI registry. No DDS, no VTK.
vg_add_library(vg_io
  SOURCES
    src/frame_stamps.cpp
    src/grey.cpp
    src/image_header.cpp
    src/image_sequence_grabber.cpp
    src/source_node.cpp
    src/source_registry.cpp
    src/source_uri.cpp
    src/spots_grabber.cpp
    src/video_file_grabber.cpp
  PUBLIC_LIBS vg_graph vg_core opencv_core
  PRIVATE_LIBS opencv_imgproc opencv_imgcodecs opencv_videoio)

if(VG_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/CMakeLists.txt)
  add_subdirectory(test)
endif()

# libFuzzer target of image decoding as the image-sequence source does it (scripts/fuzz-smoke.sh).
vg_add_fuzz(vg_image_fuzz SOURCES fuzz/image_fuzz.cpp LIBS vg_io COVER vg_io)
# ... and of video decoding as the video-file source does it.
vg_add_fuzz(vg_video_fuzz SOURCES fuzz/video_fuzz.cpp LIBS vg_io COVER vg_io)

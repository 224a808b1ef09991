# Thesis Figure 3.4 and the speed goals of docs/detect.md: one program printing a table.
if(TARGET vg_synth AND TARGET vg_detect)
  vg_add_bench(vg_detect_bench
    SOURCES detect_bench.cpp
    LIBS vg_detect vg_synth opencv_imgproc opencv_features2d)
endif()

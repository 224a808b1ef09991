# CPU time per fused pose of vg_fusion (docs/fusion.md, "Rate"): one to four cameras at 60 Hz,
# unsynchronised, on a moving device with the points' noise.
vg_add_bench(vg_fusion_bench SOURCES fusion_bench.cpp LIBS vg_fusion vg_synth)
if(TARGET vg_fusion_bench)
  target_include_directories(vg_fusion_bench
                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../tracker/fusion/test)
endif()

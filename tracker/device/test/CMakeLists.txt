# vg_device on synthetic frames with ground truth (vg_synth renders, the processors run).
vg_add_gtest(vg_device_test
  SOURCES
    mouse4d_processor_test.cpp
    mouse6d_processor_test.cpp
    mouse6d_edge_test.cpp
    laser_processor_test.cpp
  LIBS vg_device vg_synth
  TIMEOUT 60)

# Dwell and blink clicks of the laser: scripted cursor sequences and a scripted spot path on
# the synthetic screen (every edge on its expected frame).
vg_add_gtest(vg_device_clicks_test
  SOURCES laser_clicks_test.cpp
  LIBS vg_device vg_synth
  TIMEOUT 120)

# ROI tracking of the 6-DOF mouse and of the laser spot against the full search on the same
# frames.
vg_add_gtest(vg_device_roi_test
  SOURCES mouse6d_roi_test.cpp laser_roi_test.cpp
  LIBS vg_device vg_synth
  TIMEOUT 60)

# Identification with outliers: whole sequences with a fragmenting halo, hot pixels, desk
# reflections and a light beside the pattern, against the clean sequence's worst error.
vg_add_gtest(vg_device_outlier_test
  SOURCES outlier_sequence_test.cpp outlier_sequence4_test.cpp
  LIBS vg_device vg_synth
  TIMEOUT 300)

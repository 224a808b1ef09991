# vg_device on synthetic frames with ground truth (vg_synth renders, the processors run).
vg_add_gtest(vg_device_test
  SOURCES
    mouse4d_processor_test.cpp
    mouse6d_processor_test.cpp
    laser_processor_test.cpp
  LIBS vg_device vg_synth
  TIMEOUT 60)

# ROI tracking of the 6-DOF mouse and of the laser spot against the full search on the same
# frames.
vg_add_gtest(vg_device_roi_test
  SOURCES mouse6d_roi_test.cpp laser_roi_test.cpp
  LIBS vg_device vg_synth
  TIMEOUT 60)

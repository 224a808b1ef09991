# The 4-DOF mouse end to end on the synthetic camera: vg_synth -> vg_detect -> vg_pose4, through
# the measurement protocol (vg_protocol). Asserts the accuracy targets of docs/pose4.md.
if(TARGET vg_protocol)
  vg_add_gtest(vg_pose4_protocol_test
    SOURCES mouse4d_accuracy_test.cpp
    LIBS vg_protocol
    TIMEOUT 120)
endif()

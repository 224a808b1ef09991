# The 6-DOF mouse through the measurement protocol: vg_synth -> vg_detect -> vg_identify ->
# vg_pose6 (calibrated), and the trigger edges end to end.
if(TARGET vg_protocol)
  vg_add_gtest(vg_protocol_mouse6d_test
    SOURCES mouse6d_protocol_test.cpp
    LIBS vg_protocol
    TIMEOUT 120)
endif()

# Jitter, filter lag, resolution, Z and orientation range on rendered frames (reduced sweeps).
if(TARGET vg_protocol)
  vg_add_gtest(vg_protocol_mouse6d_dynamics_test
    SOURCES mouse6d_dynamics_test.cpp
    LIBS vg_protocol
    TIMEOUT 60)
  vg_add_gtest(vg_protocol_laser_test
    SOURCES laser_protocol_test.cpp
    LIBS vg_protocol
    TIMEOUT 60)
endif()

# Both mice under each camera effect at its realistic strength (the robustness table's levels).
if(TARGET vg_protocol)
  vg_add_gtest(vg_protocol_robustness_test
    SOURCES robustness_test.cpp
    LIBS vg_protocol
    TIMEOUT 300)
endif()

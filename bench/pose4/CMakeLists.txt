# Algorithm-only rate of the 4-DOF processing (goal: >= 40,000 frames/s on one core).
if(TARGET vg_protocol)
  vg_add_bench(vg_pose4_bench SOURCES pose4_bench.cpp LIBS vg_protocol)
endif()

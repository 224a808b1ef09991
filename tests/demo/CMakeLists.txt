# The README's main job, scripts/demo.sh, on this build (no install, no build): the tracker on
# the synthetic camera, vg-echo and the two off-screen viewers over loopback DDS, with the
# summary's claims checked (demo_test.sh). Serial: the clicks and the grab follow paced frames.
if(NOT TARGET vg-tracker OR NOT TARGET vg-echo OR NOT TARGET vg-viewer)
  return()
endif()
add_test(NAME vg_demo_test
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/demo_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/demo-out)
# Domain 230: above the ones vg_add_gtest hands out (from 10, one per test binary).
set_tests_properties(vg_demo_test PROPERTIES
  TIMEOUT 120 LABELS demo RUN_SERIAL TRUE ENVIRONMENT "VG_DOMAIN=230")

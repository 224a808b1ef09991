# Several hosts in network namespaces the tests make themselves (docs/deploy.md): trackers on
# two hosts, the two cameras of a rig on two (one shared), vg-fuse on a fifth, the subscriber on
# a third, one link cut and restored; then the same in a secured
# room (DDS Security) with three participants that must move nothing. Skipped (exit 77, the
# reason printed) where the machine cannot make namespaces.
if(NOT TARGET vg-tracker OR NOT TARGET vg-echo OR NOT TARGET vg-fuse OR NOT TARGET vg-synth)
  return()
endif()
set(_vg_multihost python3 ${CMAKE_CURRENT_SOURCE_DIR}/multihost_test.py
    --tracker $<TARGET_FILE:vg-tracker> --echo $<TARGET_FILE:vg-echo>
    --fuse $<TARGET_FILE:vg-fuse> --synth $<TARGET_FILE:vg-synth>
    --room-config ${CMAKE_SOURCE_DIR}/scripts/dds-room-config.sh
    --room-security ${CMAKE_SOURCE_DIR}/scripts/dds-room-security.sh)
# With VTK, host 3 of the plain room also runs vg-viewer off screen on the lab bench scene.
set(_vg_viewer_args)
if(TARGET vg-viewer)
  set(_vg_viewer_args --viewer $<TARGET_FILE:vg-viewer>
      --scene ${CMAKE_SOURCE_DIR}/scenes/lab-bench.json)
endif()
add_test(NAME vg_multihost_test COMMAND ${_vg_multihost} ${_vg_viewer_args})
add_test(NAME vg_multihost_secure_test COMMAND ${_vg_multihost} --secure)
# Serial: their checks are about timing (gaps, notice of a loss) on a 2-core machine, and each
# runs up to five trackers and a software-rendered viewer.
set_tests_properties(vg_multihost_test vg_multihost_secure_test PROPERTIES
  TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS deploy RUN_SERIAL TRUE)

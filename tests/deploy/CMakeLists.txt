# Several hosts in network namespaces the tests make themselves (docs/deploy.md): trackers on
# two hosts, the subscriber on a third, one link cut and restored; then the same in a secured
# room (DDS Security) with three participants that must move nothing. Skipped (exit 77, the
# reason printed) where the machine cannot make namespaces.
if(NOT TARGET vg-tracker OR NOT TARGET vg-echo)
  return()
endif()
set(_vg_multihost python3 ${CMAKE_CURRENT_SOURCE_DIR}/multihost_test.py
    --tracker $<TARGET_FILE:vg-tracker> --echo $<TARGET_FILE:vg-echo>
    --room-config ${CMAKE_SOURCE_DIR}/scripts/dds-room-config.sh
    --room-security ${CMAKE_SOURCE_DIR}/scripts/dds-room-security.sh)
add_test(NAME vg_multihost_test COMMAND ${_vg_multihost})
add_test(NAME vg_multihost_secure_test COMMAND ${_vg_multihost} --secure)
set_tests_properties(vg_multihost_test vg_multihost_secure_test PROPERTIES
  TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS deploy)

# vg-scenario and the shipped interaction scenarios, run by CTest under Xvfb over real DDS.
# vg_scenario_file: the scenario format alone (no VTK, no DDS), also for the fuzz target.
add_library(vg_scenario_file STATIC src/scenario_file.cpp)
target_include_directories(vg_scenario_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vg_scenario_file PUBLIC vg_scene vg_record)
vg_set_warnings(vg_scenario_file)
add_library(vg_scenario STATIC src/scenario_runner.cpp)
target_include_directories(vg_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vg_scenario
  PUBLIC vg_scenario_file vgTrackerStyleInternal vgInteractionTesting vg_scene vg_record vg_dds vg_idl)
vg_set_warnings(vg_scenario)

# libFuzzer target of the scenario file: only with clang, see scripts/fuzz-smoke.sh.
if(VG_BUILD_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(vg_scenario_file PRIVATE -fsanitize=fuzzer-no-link)
  add_executable(vg_scenario_fuzz fuzz/scenario_fuzz.cpp)
  target_link_libraries(vg_scenario_fuzz PRIVATE vg_scenario_file)
  target_compile_options(vg_scenario_fuzz PRIVATE -fsanitize=fuzzer,address)
  target_link_options(vg_scenario_fuzz PRIVATE -fsanitize=fuzzer,address)
  vg_set_warnings(vg_scenario_fuzz)
endif()

add_executable(vg-scenario src/main.cpp)
target_link_libraries(vg-scenario PRIVATE vg_scenario vg_cli CLI11::CLI11)
vg_set_warnings(vg-scenario)
vtk_module_autoinit(TARGETS vg-scenario MODULES ${VTK_LIBRARIES})

if(VG_BUILD_TESTS)
  # The scenario file's limits, and bad scenes, meshes and scenarios given to the built tools
  # (files written by the tests into temporary directories; docs/reliability.md).
  vg_add_gtest(vg_scenario_file_test
    SOURCES test/scenario_file_test.cpp
    LIBS vg_scenario_file
    TIMEOUT 60)
  get_property(_domain GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN)
  math(EXPR _next "${_domain} + 1")
  set_property(GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN ${_next})
  add_test(NAME vg_scenario_bad_inputs
    COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" ${CMAKE_CURRENT_SOURCE_DIR}/test/bad_inputs_test.sh
            $<TARGET_FILE:vg-viewer> $<TARGET_FILE:vg-scenario>
            ${CMAKE_CURRENT_SOURCE_DIR}/../../scenes/meshes ${_domain})
  set_tests_properties(vg_scenario_bad_inputs PROPERTIES TIMEOUT 120 LABELS "vtk;scenario"
    PASS_REGULAR_EXPRESSION "bad inputs: 26 of 26 cases refused as expected"
    ENVIRONMENT "CYCLONEDDS_URI=file://${VG_DDS_CONFIG}")
  # One CTest test per scenario, each on its own DDS domain (shared counter of vg_add_gtest).
  file(GLOB _vg_scenarios RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/scenarios
       ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/*.json)
  list(SORT _vg_scenarios)
  foreach(s IN LISTS _vg_scenarios)
    get_filename_component(_name ${s} NAME_WE)
    get_property(_domain GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN)
    math(EXPR _next "${_domain} + 1")
    set_property(GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN ${_next})
    add_test(NAME vg_scenario_${_name}
      COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:vg-scenario>
              ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/${s} --domain ${_domain}
              --out ${CMAKE_CURRENT_BINARY_DIR}/failed)
    set_tests_properties(vg_scenario_${_name} PROPERTIES TIMEOUT 60 LABELS "vtk;scenario"
      ENVIRONMENT "CYCLONEDDS_URI=file://${VG_DDS_CONFIG}")
  endforeach()
  # Scenarios that must fail with a readable report and the right exit status: a wrong
  # expectation (exit 1, the failing check named with its line), a malformed file (exit 2,
  # file:line:column).
  set(_vg_expect_expect-failure "FAIL  [^ ]*expect-failure.json:[0-9]+  object_at red-cube.*exit status 1")
  set(_vg_expect_malformed-scenario "malformed-scenario.json:4:[0-9]+: malformed JSON.*exit status 2")
  set(_vg_expect_bad-timeline-sample "bad-timeline-sample.json:7:[0-9]+: /timeline/1/state: bad sample: .*unknown state .*exit status 2")
  set(_vg_expect_missing-mesh "broken-scene.json:3:[0-9]+: /objects/0/mesh: mesh file does not exist.*exit status 2")
  foreach(s IN ITEMS expect-failure malformed-scenario bad-timeline-sample missing-mesh)
    get_property(_domain GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN)
    math(EXPR _next "${_domain} + 1")
    set_property(GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN ${_next})
    add_test(NAME vg_scenario_${s}
      COMMAND sh -c "\"$@\" 2>&1; echo \"exit status $?\"" sh
              xvfb-run -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:vg-scenario>
              ${CMAKE_CURRENT_SOURCE_DIR}/negative/${s}.json --domain ${_domain})
    set_tests_properties(vg_scenario_${s} PROPERTIES TIMEOUT 60 LABELS "vtk;scenario"
      PASS_REGULAR_EXPRESSION "${_vg_expect_${s}}"
      ENVIRONMENT "CYCLONEDDS_URI=file://${VG_DDS_CONFIG}")
  endforeach()
endif()

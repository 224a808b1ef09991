# vg-viewer: a scene and the plugin, on screen or off screen, with screenshots.
add_executable(vg-viewer main.cpp)
target_link_libraries(vg-viewer PRIVATE vg_scenario vg_cli CLI11::CLI11)
vg_set_warnings(vg-viewer)
vtk_module_autoinit(TARGETS vg-viewer MODULES ${VTK_LIBRARIES})
install(TARGETS vg-viewer RUNTIME DESTINATION bin)

if(VG_BUILD_TESTS)
  # The viewer shows both shipped scenes off screen, and refuses a broken scene readably.
  foreach(scene IN ITEMS lab-bench presentation-screen)
    add_test(NAME vg_viewer_${scene}
      COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:vg-viewer>
              ${CMAKE_CURRENT_SOURCE_DIR}/../../scenes/${scene}.json --offscreen --no-dds
              --size 320x240 --duration 0.1
              --overwrite --screenshot ${CMAKE_CURRENT_BINARY_DIR}/${scene}.png)
    set_tests_properties(vg_viewer_${scene} PROPERTIES TIMEOUT 60 LABELS vtk
      PASS_REGULAR_EXPRESSION "screenshot: .*${scene}.png")
  endforeach()
  # A recorded session (0.15 s long) replayed straight into the viewer (no DDS); after it the
  # device is silent, so by the end of the run it is shown lost, holding its last state. The
  # session grabs the green cylinder, moves it 2 cm and lets go: the final report says so.
  add_test(NAME vg_viewer_replay
    COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:vg-viewer>
            ${CMAKE_CURRENT_SOURCE_DIR}/../../scenes/lab-bench.json --offscreen --no-dds
            --size 320x240 --duration 1.0
            --replay ${CMAKE_CURRENT_SOURCE_DIR}/../scenario/scenarios/recorded-session.jsonl)
  set_tests_properties(vg_viewer_replay PROPERTIES TIMEOUT 60 LABELS vtk
    PASS_REGULAR_EXPRESSION "manipulate \\(mouse6d\\): lost - holding last state \\[tracker: tracking, 71 Hz, replayed\\].*samples 13, dropped 0\nobjects moved: green-cylinder 2.0 cm; selected: none; held: none")
  # A bad command line (a DDS domain Cyclone cannot use) is refused before any window: exit 2.
  add_test(NAME vg_viewer_bad_domain
    COMMAND sh -c "\"$@\" 2>&1; echo \"exit status $?\"" sh $<TARGET_FILE:vg-viewer>
            ${CMAKE_CURRENT_SOURCE_DIR}/../../scenes/lab-bench.json --domain 300)
  set_tests_properties(vg_viewer_bad_domain PROPERTIES TIMEOUT 30 LABELS vtk
    PASS_REGULAR_EXPRESSION "--domain: Value 300 not in range 0 to 232.*exit status 2")
endif()

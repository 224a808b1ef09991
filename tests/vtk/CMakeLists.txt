# With VG_BUILD_VTK=OFF (the ThreadSanitizer build) the plugin folder is not added, but its
# VTK-free input half still is, so its threaded tests run under TSan.
if(NOT TARGET vg_vtk_input)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../vtk_plugin/input
                   ${CMAKE_CURRENT_BINARY_DIR}/vtk_plugin_input)
endif()

# docs/vtk.md's application built against a plugin-only install of the package.
if(VG_BUILD_VTK AND VG_BUILD_TESTS AND TARGET vgTrackerStyle)
  get_property(_domain GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN)
  math(EXPR _next "${_domain} + 1")
  set_property(GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN ${_next})
  add_test(NAME vg_vtk_install_consumer
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.sh ${CMAKE_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/consumer-work)
  set_tests_properties(vg_vtk_install_consumer PROPERTIES TIMEOUT 900 LABELS vtk
    PASS_REGULAR_EXPRESSION "attached: vgInteractorStyleTracker, samples accepted 2, played 1"
    ENVIRONMENT "VG_TEST_DOMAIN=${_domain}")
endif()

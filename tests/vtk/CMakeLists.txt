# With VG_BUILD_VTK=OFF (the ThreadSanitizer build) the plugin folder is not added, but its
# VTK-free input half still is, so its threaded tests run under TSan.
if(NOT TARGET vg_vtk_input)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../vtk_plugin/input
                   ${CMAKE_CURRENT_BINARY_DIR}/vtk_plugin_input)
endif()

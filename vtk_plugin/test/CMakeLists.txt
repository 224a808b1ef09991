# Unit tests of the plugin's VTK classes; they render off-screen, so they run under Xvfb.
vg_add_gtest(vg_vtk_plugin_test
  SOURCES plugin_test.cpp pick_locators_test.cpp
  LIBS vgTrackerStyleInternal vg_scene
  XVFB
  TIMEOUT 60)
if(TARGET vg_vtk_plugin_test)
  target_compile_definitions(vg_vtk_plugin_test PRIVATE
    VG_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../scenes")
  vtk_module_autoinit(TARGETS vg_vtk_plugin_test MODULES ${VTK_LIBRARIES})
endif()

# Mesh files that lie about their contents (docs/reliability.md); no window, so no Xvfb.
vg_add_gtest(vg_vtk_mesh_test
  SOURCES mesh_test.cpp
  LIBS vgTrackerStyle vg_scene
  TIMEOUT 60)
if(TARGET vg_vtk_mesh_test)
  vtk_module_autoinit(TARGETS vg_vtk_mesh_test MODULES ${VTK_LIBRARIES})
endif()

# Unit tests of the plugin's VTK classes; they render off-screen, so they run under Xvfb.
# The grab test's shapes (a parametric torus, an extruded L) need two more VTK modules.
set(_vg_plugin_vtk_libraries ${VTK_LIBRARIES})
find_package(VTK 9.1 REQUIRED COMPONENTS CommonComputationalGeometry FiltersModeling)
vg_add_gtest(vg_vtk_plugin_test
  SOURCES plugin_test.cpp pick_locators_test.cpp laser_region_test.cpp grab_test.cpp
    stereo_test.cpp head_navigation_test.cpp
  LIBS vgTrackerStyleInternal vg_scene VTK::CommonComputationalGeometry VTK::FiltersModeling
  LABELS vtk
  XVFB
  TIMEOUT 60)
if(TARGET vg_vtk_plugin_test)
  target_compile_definitions(vg_vtk_plugin_test PRIVATE
    VG_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../scenes")
  vtk_module_autoinit(TARGETS vg_vtk_plugin_test MODULES ${_vg_plugin_vtk_libraries})
endif()

# Mesh files that lie about their contents (docs/reliability.md); no window, so no Xvfb.
vg_add_gtest(vg_vtk_mesh_test
  SOURCES mesh_test.cpp
  LIBS vgTrackerStyle vg_scene
  LABELS vtk
  TIMEOUT 60)
if(TARGET vg_vtk_mesh_test)
  vtk_module_autoinit(TARGETS vg_vtk_mesh_test MODULES ${_vg_plugin_vtk_libraries})
endif()

# The new user's application (trackball style, a box widget, shared properties, actors with a
# Position, actors added later) with the tracker attached beside its style, and VTK's own 3-D
# widgets under the 6-DOF mouse; fed through the in-process input source, and one run over
# loopback DDS (Xvfb).
find_package(VTK 9.1 REQUIRED COMPONENTS InteractionWidgets)
vg_add_gtest(vg_vtk_attach_test
  SOURCES attach_test.cpp widgets_test.cpp dds_attach_test.cpp
  LIBS vgTrackerStyleInternal vg_scene vg_dds VTK::InteractionWidgets
  LABELS vtk
  XVFB
  TIMEOUT 60)
if(TARGET vg_vtk_attach_test)
  vtk_module_autoinit(TARGETS vg_vtk_attach_test
    MODULES ${_vg_plugin_vtk_libraries} VTK::InteractionWidgets)
endif()

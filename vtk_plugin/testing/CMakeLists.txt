# vgInteractionTesting: interaction tests of any VTK application with the tracker attached
# (docs/vtk.md, "Testing your application"): vgInteractionPlayer plays a timeline of tracker
# samples (in-process or over DDS), vgInteractionCheck checks props and screenshots,
# vg/vtk/vgInteractionGTest.h makes GoogleTest assertions of the checks. A shared library
# installed with the plugin package; its DDS layer and record model are inside it.
set(_vg_testing_headers
  include/vg/vtk/vgImageCompare.h
  include/vg/vtk/vgInteractionCheck.h
  include/vg/vtk/vgInteractionGTest.h
  include/vg/vtk/vgInteractionPlayer.h)
add_library(vgInteractionTesting SHARED
  src/vgImageCompare.cpp
  src/vgInteractionCheck.cpp
  src/vgInteractionPlayer.cpp)
add_library(VisionGraph::vgInteractionTesting ALIAS vgInteractionTesting)
target_include_directories(vgInteractionTesting
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(vgInteractionTesting
  PUBLIC vgTrackerStyle ${VTK_LIBRARIES}
  PRIVATE vg_dds vg_record)
target_link_options(vgInteractionTesting PRIVATE "LINKER:--exclude-libs,ALL")
# Installed, it finds libvgTrackerStyle beside itself (whoever loads it: an application, or
# the vgvtktesting Python module, whose own RPATH does not reach a library's dependencies).
set_target_properties(vgInteractionTesting PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
  INSTALL_RPATH "$ORIGIN")
vg_set_warnings(vgInteractionTesting)
vtk_module_autoinit(TARGETS vgInteractionTesting MODULES ${VTK_LIBRARIES})

include(GNUInstallDirs)
install(TARGETS vgInteractionTesting EXPORT VisionGraphVtkTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT VisionGraphVtk
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT VisionGraphVtk
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT VisionGraphVtk)
install(FILES ${_vg_testing_headers} DESTINATION include/vg/vtk COMPONENT VisionGraphVtk)

if(VG_BUILD_TESTS AND NOT VG_PLUGIN_ONLY)
  # A plain VTK application (no project scene) tested with the player: in-process and over
  # loopback DDS (Xvfb).
  vg_add_gtest(vg_vtk_interaction_testing_test
    SOURCES test/interaction_player_test.cpp test/interaction_check_test.cpp
    LIBS vgInteractionTesting
    LABELS vtk
    XVFB
    TIMEOUT 90)
  if(TARGET vg_vtk_interaction_testing_test)
    vtk_module_autoinit(TARGETS vg_vtk_interaction_testing_test MODULES ${VTK_LIBRARIES})
  endif()
endif()

# The VTK interactor-style plugin, the viewer and the scenario runner (docs/vtk.md).
# Depends on idl/, dds/, record/, scenes/ and VTK; never on detection code.
#   input/     vg_vtk_input: the VTK-free hand-over, filter, health, motion shaping (tsan tests)
#   plugin/    vgTrackerStyle: the vg* VTK classes (a shared library, installed as a CMake
#              package: find_package(VisionGraphVtk) + vgAttachTrackerStyle(...))
#   testing/   vgInteractionTesting: plays tracker timelines into an application, checks
#              (installed with the package)
#   viewer/    vg-viewer;  scenario/  vg-scenario and the scenario tests;  test/  unit tests
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonMath CommonTransforms CommonDataModel CommonExecutionModel
  FiltersSources FiltersCore IOGeometry IOPLY IOXML IOImage ImagingCore
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingUI InteractionStyle)
add_subdirectory(input)
add_subdirectory(plugin)
add_subdirectory(testing)
if(VG_PLUGIN_ONLY)
  return()
endif()
foreach(d viewer scenario test perf)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()

# The VTK interactor-style plugin, the viewer and the scenario runner (docs/vtk.md).
# Depends on idl/, dds/, record/, scenes/ and VTK; never on detection code.
#   input/     vg_vtk_input: the VTK-free hand-over, filter, health, motion shaping (tsan tests)
#   plugin/    vgTrackerStyle: the vg* VTK classes (a shared library, installed as a CMake
#              package: find_package(VisionGraphVtk) + vgAttachTrackerStyle(...))
#   testing/   vgInteractionTesting: plays tracker timelines into an application, checks
#              (installed with the package)
#   python/    vgvtk: the vg* classes wrapped for Python (VG_PYTHON)
#   viewer/    vg-viewer;  scenario/  vg-scenario and the scenario tests;  test/  unit tests
# Python 3 for the vgvtk module (python/): found before VTK, whose imported Python targets
# name Python3::Module and are resolved where VTK is first found.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # The distribution's interpreter, which python3-vtk9 is built for (a pyenv or venv python
  # first on PATH may not have vtk).
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3 QUIET COMPONENTS Interpreter Development.Module)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonMath CommonTransforms CommonDataModel CommonExecutionModel
  FiltersSources FiltersCore IOGeometry IOPLY IOXML IOImage ImagingCore
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingUI InteractionStyle)
add_subdirectory(input)
add_subdirectory(plugin)
add_subdirectory(testing)
add_subdirectory(python)  # the vgvtk Python module (VG_PYTHON)
if(VG_PLUGIN_ONLY)
  return()
endif()
foreach(d viewer scenario test perf)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()

# The VTK plugin's latency benchmark (a program that prints figures; docs/vtk.md).
if(VG_BUILD_VTK AND TARGET vgTrackerStyle)
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore FiltersSources RenderingCore
               RenderingOpenGL2 RenderingFreeType RenderingUI InteractionStyle)
  vg_add_bench(vg_vtk_latency_bench
    SOURCES vtk_latency_bench.cpp
    LIBS vgTrackerStyleInternal vg_scene vg_dds vg_record)
  if(TARGET vg_vtk_latency_bench)
    target_compile_definitions(vg_vtk_latency_bench PRIVATE
      VG_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../scenes")
    vtk_module_autoinit(TARGETS vg_vtk_latency_bench MODULES ${VTK_LIBRARIES})
  endif()
  # Laser picks with and without the plugin's cell locators, 2k to 8M triangles.
  vg_add_bench(vg_vtk_pick_bench SOURCES pick_bench.cpp LIBS vgTrackerStyleInternal)
  if(TARGET vg_vtk_pick_bench)
    vtk_module_autoinit(TARGETS vg_vtk_pick_bench MODULES ${VTK_LIBRARIES})
  endif()
endif()

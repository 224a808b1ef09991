# vgTrackerStyle: the plugin's VTK classes. A shared library so that an installed copy
# carries its private static dependencies (DDS layer, IDL types, record model, input half)
# inside it; its public interface is VTK and the scene model (vg_scene) only.
set(_vg_plugin_headers
  include/vg/vtk/vgAttach.h
  include/vg/vtk/vgHeadTracker.h
  include/vg/vtk/vgInteractorStyleTracker.h
  include/vg/vtk/vgLaserSelector.h
  include/vg/vtk/vgManipulator.h
  include/vg/vtk/vgNavigator.h
  include/vg/vtk/vgSceneView.h
  include/vg/vtk/vgStatusOverlay.h
  include/vg/vtk/vgTrackerMath.h)
add_library(vgTrackerStyle SHARED
  src/vgAttach.cpp
  src/vgHeadTracker.cpp
  src/vgInteractorStyleTracker.cpp
  src/vgLaserSelector.cpp
  src/vgManipulator.cpp
  src/vgMeshCheck.cpp
  src/vgMeshReader.cpp
  src/vgNavigator.cpp
  src/vgSceneView.cpp
  src/vgStatusOverlay.cpp
  src/vgTrackerInputSource.cpp
  src/vgTrackerMath.cpp)
add_library(VisionGraph::vgTrackerStyle ALIAS vgTrackerStyle)
target_include_directories(vgTrackerStyle
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vgTrackerStyle
  PUBLIC vg_scene ${VTK_LIBRARIES}
  PRIVATE vg_vtk_input vg_dds vg_record)
# Keep the private static libraries' symbols inside the shared library.
target_link_options(vgTrackerStyle PRIVATE "LINKER:--exclude-libs,ALL")
set_target_properties(vgTrackerStyle PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
vg_set_warnings(vgTrackerStyle)
vtk_module_autoinit(TARGETS vgTrackerStyle MODULES ${VTK_LIBRARIES})

# vgTrackerStyleInternal: what our own tools (viewer, scenario runner, tests, benchmark) use
# on top: the input source header, which speaks vg::record types.
add_library(vgTrackerStyleInternal INTERFACE)
target_include_directories(vgTrackerStyleInternal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_link_libraries(vgTrackerStyleInternal INTERFACE vgTrackerStyle vg_record)

# The installed CMake package: find_package(VisionGraphVtk) gives VisionGraph::vgTrackerStyle.
# Component VisionGraphVtk: cmake --install <build> --component VisionGraphVtk --prefix <dir>.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS vgTrackerStyle vg_scene EXPORT VisionGraphVtkTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT VisionGraphVtk
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT VisionGraphVtk
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT VisionGraphVtk)
install(FILES ${_vg_plugin_headers} DESTINATION include/vg/vtk COMPONENT VisionGraphVtk)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../../scenes/include/vg/scene DESTINATION include/vg
  COMPONENT VisionGraphVtk)
install(EXPORT VisionGraphVtkTargets NAMESPACE VisionGraph::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/VisionGraphVtk COMPONENT VisionGraphVtk)
configure_package_config_file(VisionGraphVtkConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/VisionGraphVtkConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/VisionGraphVtk)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/VisionGraphVtkConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/VisionGraphVtkConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/VisionGraphVtkConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/VisionGraphVtk COMPONENT VisionGraphVtk)

# libFuzzer target of the mesh files (scripts/fuzz-smoke.sh, docs/reliability.md): the mesh
# reader and its checks compiled into the target, not the whole plugin.
vg_add_fuzz(vg_mesh_fuzz
  SOURCES fuzz/mesh_fuzz.cpp src/vgMeshReader.cpp src/vgMeshCheck.cpp
  LIBS vg_scene ${VTK_LIBRARIES})
if(TARGET vg_mesh_fuzz)
  target_include_directories(vg_mesh_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
    ${CMAKE_CURRENT_SOURCE_DIR}/src)
endif()

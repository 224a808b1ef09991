# vgTrackerStyle: the plugin's VTK classes. A shared library so that an installed copy
# carries its private static dependencies (DDS layer, IDL types, record model, input half)
# inside it; its public interface is VTK, the scene model (vg_scene) and the sample types
# (vg/record/samples.hpp, header only) that vgTrackerInputSource takes.
set(_vg_plugin_headers
  include/vg/vtk/vgAttach.h
  include/vg/vtk/vgHeadTracker.h
  include/vg/vtk/vgInteractorStyleTracker.h
  include/vg/vtk/vgLaserSelector.h
  include/vg/vtk/vgManipulator.h
  include/vg/vtk/vgNavigator.h
  include/vg/vtk/vgPickLocators.h
  include/vg/vtk/vgSceneView.h
  include/vg/vtk/vgStatusOverlay.h
  include/vg/vtk/vgTrackerInputSource.h
  include/vg/vtk/vgTrackerMath.h)
add_library(vgTrackerStyle SHARED
  src/vgAttach.cpp
  src/vgHeadTracker.cpp
  src/vgInteractorStyleTracker.cpp
  src/vgInteractorStyleTrackerAttach.cpp
  src/vgLaserSelector.cpp
  src/vgManipulator.cpp
  src/vgMeshCheck.cpp
  src/vgMeshReader.cpp
  src/vgNavigator.cpp
  src/vgPickLocators.cpp
  src/vgSceneView.cpp
  src/vgStatusOverlay.cpp
  src/vgTrackerInputSource.cpp
  src/vgTrackerMath.cpp)
add_library(VisionGraph::vgTrackerStyle ALIAS vgTrackerStyle)
target_include_directories(vgTrackerStyle
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/record/include>
         $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/tracker/core/include>
         $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The headers use C++17 (std::optional, std::variant, nested namespaces): a usage requirement,
# so a consumer's target gets at least C++17 whatever its own setting.
target_compile_features(vgTrackerStyle PUBLIC cxx_std_17)
target_link_libraries(vgTrackerStyle
  PUBLIC vg_scene ${VTK_LIBRARIES}
  PRIVATE vg_vtk_input vg_dds vg_record)
# Keep the private static libraries' symbols inside the shared library.
target_link_options(vgTrackerStyle PRIVATE "LINKER:--exclude-libs,ALL")
set_target_properties(vgTrackerStyle PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
vg_set_warnings(vgTrackerStyle)
vtk_module_autoinit(TARGETS vgTrackerStyle MODULES ${VTK_LIBRARIES})

# vgTrackerStyleInternal: what our own tools (viewer, scenario runner, tests, benchmark) use
# on top: the record model's functions (validation, JSONL), linked statically.
add_library(vgTrackerStyleInternal INTERFACE)
target_link_libraries(vgTrackerStyleInternal INTERFACE vgTrackerStyle vg_record)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS vgTrackerStyle vg_scene EXPORT VisionGraphVtkTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT VisionGraphVtk
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT VisionGraphVtk
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT VisionGraphVtk)
install(FILES ${_vg_plugin_headers} DESTINATION include/vg/vtk COMPONENT VisionGraphVtk)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/include/vg/scene DESTINATION include/vg
  COMPONENT VisionGraphVtk)
# The sample types vgTrackerInputSource::Push takes (plain structs, header only).
install(FILES ${PROJECT_SOURCE_DIR}/record/include/vg/record/samples.hpp
  DESTINATION include/vg/record COMPONENT VisionGraphVtk)
install(FILES ${PROJECT_SOURCE_DIR}/tracker/core/include/vg/core/tracking_state.hpp
  DESTINATION include/vg/core COMPONENT VisionGraphVtk)
# The loopback DDS configuration (docs/dds.md): VisionGraphVtk_DDS_CONFIG in the package.
install(FILES ${PROJECT_SOURCE_DIR}/config/cyclonedds-loopback.xml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/VisionGraph COMPONENT VisionGraphVtk)
install(EXPORT VisionGraphVtkTargets NAMESPACE VisionGraph::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/VisionGraphVtk COMPONENT VisionGraphVtk)
set(VG_INSTALL_DDS_CONFIG ${CMAKE_INSTALL_DATADIR}/VisionGraph/cyclonedds-loopback.xml)
configure_package_config_file(VisionGraphVtkConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/VisionGraphVtkConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/VisionGraphVtk
  PATH_VARS VG_INSTALL_DDS_CONFIG)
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

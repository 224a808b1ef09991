# vg_scene: the JSON scene format as plain values, and located JSON errors. No VTK: the VTK
# plugin turns a vg::scene::Scene into actors. The *.json files here are the shipped scenes.
vg_add_library(vg_scene
  SOURCES src/json_file.cpp src/scene_loader.cpp
  PUBLIC_LIBS nlohmann_json::nlohmann_json)
target_include_directories(vg_scene PUBLIC $<INSTALL_INTERFACE:include>)

vg_add_gtest(vg_scene_test
  SOURCES test/json_file_test.cpp test/scene_loader_test.cpp
  LIBS vg_scene
  TIMEOUT 30)
if(TARGET vg_scene_test)
  target_compile_definitions(vg_scene_test PRIVATE VG_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

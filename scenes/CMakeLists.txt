# vg_scene: the JSON scene format as plain values, and located JSON errors. No VTK: the VTK
# plugin turns a vg::scene::Scene into actors. The *.json files here are the shipped scenes.
vg_add_library(vg_scene
  SOURCES src/json_file.cpp src/scene_loader.cpp
  PUBLIC_LIBS nlohmann_json::nlohmann_json)
target_include_directories(vg_scene PUBLIC $<INSTALL_INTERFACE:include>)

vg_add_gtest(vg_scene_test
  SOURCES test/json_file_test.cpp test/scene_loader_test.cpp
  LIBS vg_scene
  LABELS asan
  TIMEOUT 30)
if(TARGET vg_scene_test)
  target_compile_definitions(vg_scene_test PRIVATE VG_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

# libFuzzer target of the scene loader: only with clang, see scripts/fuzz-smoke.sh.
if(VG_BUILD_FUZZ)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # Coverage feedback from the loader itself, not only from the target's file.
    target_compile_options(vg_scene PRIVATE -fsanitize=fuzzer-no-link)
    add_executable(vg_scene_fuzz fuzz/scene_fuzz.cpp)
    target_link_libraries(vg_scene_fuzz PRIVATE vg_scene)
    target_compile_options(vg_scene_fuzz PRIVATE -fsanitize=fuzzer,address)
    target_link_options(vg_scene_fuzz PRIVATE -fsanitize=fuzzer,address)
    vg_set_warnings(vg_scene_fuzz)
  else()
    message(STATUS "vg_scene_fuzz: VG_BUILD_FUZZ needs clang; skipped with ${CMAKE_CXX_COMPILER_ID}")
  endif()
endif()

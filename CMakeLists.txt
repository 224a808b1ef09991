cmake_minimum_required(VERSION 3.25)
# C is needed by the idlc-generated sources and by VTK's MPI link interface (docs/design.md 3).
project(VisionGraph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(VG_WERROR "Treat warnings as errors" OFF)
option(VG_BUILD_TESTS "Build the tests" ON)
option(VG_BUILD_BENCH "Build the benchmarks" ON)
option(VG_BUILD_VTK "Build the VTK plugin, viewer and scenario runner" ON)
option(VG_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
# Only the VTK plugin's package (vgTrackerStyle and what it links: DDS layer, IDL types, record
# model, scene model): no tracker, tools, tests or benchmarks, so OpenCV, Eigen, CLI11,
# GoogleTest and Google Benchmark are not needed (docs/vtk.md, "Build only the plugin").
option(VG_PLUGIN_ONLY "Build only the VTK plugin package" OFF)
if(VG_PLUGIN_ONLY)
  set(VG_BUILD_TESTS OFF)
  set(VG_BUILD_BENCH OFF)
  set(VG_BUILD_FUZZ OFF)
  set(VG_BUILD_VTK ON)
endif()
set(VG_SANITIZER "" CACHE STRING "Sanitizers: '', 'address;undefined' or 'thread'")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(VgHelpers)

find_package(Threads REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
if(NOT VG_PLUGIN_ONLY)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d features2d highgui)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(CLI11 REQUIRED)
endif()

if(VG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()
if(VG_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# The loopback DDS configuration every test, benchmark and demo uses (docs/design.md 3).
set(VG_DDS_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/config/cyclonedds-loopback.xml)

# Modules, lowest layer first. Image and pose code (tracker/core, detect, synth, pose)
# depend on neither DDS nor VTK; vtk_plugin depends on idl/, dds/, record/ and scenes/ only.
set(VG_MODULES
  idl
  cli
  record
  dds
  ros2
  pointer
  tracker/core
  tracker/graph
  tracker/camera
  tracker/synth
  tracker/detect
  tracker/identify
  tracker/pose4
  tracker/pose6
  tracker/filter
  tracker/calib
  tracker/fusion
  tracker/capture
  tracker/io
  tracker/device
  tracker/publish
  tracker/protocol
  tracker/app
  scenes
  vtk_plugin
  tests
  bench
)
if(VG_PLUGIN_ONLY)
  set(VG_MODULES idl record dds tracker/core scenes vtk_plugin)
endif()
foreach(m IN LISTS VG_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    if(m STREQUAL "vtk_plugin" AND NOT VG_BUILD_VTK)
      continue()
    endif()
    add_subdirectory(${m})
  endif()
endforeach()

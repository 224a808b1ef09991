# vg-pointer: the laser's cursor as the X11 desktop pointer (XTest). The mapping and the
# following logic (vg_pointer) know no X11; XTestPointer is the one X11 part.
find_package(X11)
if(NOT X11_FOUND OR NOT X11_XTest_FOUND)
  message(STATUS "X11 or XTest (libxtst-dev) not found: vg-pointer is not built")
  return()
endif()
vg_add_library(vg_pointer
  SOURCES src/region.cpp src/cursor_follower.cpp
  PUBLIC_LIBS vg_record)
vg_add_library(vg_pointer_x11
  SOURCES src/xtest_pointer.cpp
  PUBLIC_LIBS vg_pointer
  PRIVATE_LIBS X11::X11 X11::Xtst)

add_executable(vg-pointer app/vg_pointer_main.cpp)
target_link_libraries(vg-pointer PRIVATE vg_pointer_x11 vg_cli vg_dds CLI11::CLI11)
vg_set_warnings(vg-pointer)

if(VG_BUILD_TESTS)
  add_subdirectory(test)
endif()

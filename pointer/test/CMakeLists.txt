vg_add_gtest(vg_pointer_test
  SOURCES region_test.cpp cursor_follower_test.cpp cli_test.cpp
  LIBS vg_pointer
  TIMEOUT 30)
if(TARGET vg_pointer_test)
  target_include_directories(vg_pointer_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/app)
  target_compile_definitions(vg_pointer_test PRIVATE VG_POINTER_EXE="$<TARGET_FILE:vg-pointer>")
  add_dependencies(vg_pointer_test vg-pointer)
endif()

# vg-pointer against a real X server (Xvfb, 1280x1024): a scripted laser path published on
# loopback DDS, the pointer read back with XQueryPointer, a click counted by a test window.
vg_add_gtest(vg_pointer_xvfb_test
  SOURCES xvfb_test.cpp
  LIBS vg_dds X11::X11
  TIMEOUT 120
  XVFB)
if(TARGET vg_pointer_xvfb_test)
  target_include_directories(vg_pointer_xvfb_test PRIVATE ${CMAKE_SOURCE_DIR}/dds/test)
  target_compile_definitions(vg_pointer_xvfb_test PRIVATE
    VG_POINTER_EXE="$<TARGET_FILE:vg-pointer>")
  add_dependencies(vg_pointer_xvfb_test vg-pointer)
endif()

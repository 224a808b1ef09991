if(NOT VG_BUILD_TESTS)
  return()
endif()
# Each subfolder is one topic, owned by the module it exercises; it is added when it has a
# CMakeLists.txt of its own.
file(GLOB _vg_subdirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _vg_subdirs)
foreach(d IN LISTS _vg_subdirs)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${d} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()

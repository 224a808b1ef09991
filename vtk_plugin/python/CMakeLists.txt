# vgvtk: the plugin's public vg* classes as a Python module beside Debian's VTK modules
# (docs/vtk.md, "Python"). VTK's wrapper tools (vtkWrapHierarchy, vtkWrapPython,
# vtkWrapPythonInit) are run on the headers as vtk_module_wrap_python runs them on a VTK
# module; vgTrackerStyle itself stays an ordinary shared library.
#
# VG_PYTHON: ON by default when VTK was built with Python wrapping and its Python (3.11 on
# Debian 12, with development files and python3-vtk9) is found; OFF otherwise.
# (Python 3 itself is looked for in ../CMakeLists.txt, before VTK.)
set(_vg_python_missing "")
if(NOT VTK_WRAP_PYTHON)
  set(_vg_python_missing "VTK without Python wrapping (VTK_WRAP_PYTHON is OFF)")
else()
  if(NOT Python3_FOUND)
    set(_vg_python_missing "Python 3 with development files (python3-dev) not found")
  else()
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import vtkmodules.vtkInteractionStyle"
      RESULT_VARIABLE _vg_vtk_import OUTPUT_QUIET ERROR_QUIET)
    if(NOT _vg_vtk_import EQUAL 0)
      set(_vg_python_missing "${Python3_EXECUTABLE} cannot import vtkmodules (python3-vtk9)")
    endif()
  endif()
endif()
if(_vg_python_missing)
  option(VG_PYTHON "Build the vgvtk Python module of the VTK plugin" OFF)
else()
  option(VG_PYTHON "Build the vgvtk Python module of the VTK plugin" ON)
endif()
if(NOT VG_PYTHON)
  if(_vg_python_missing)
    message(STATUS "VG_PYTHON: OFF (${_vg_python_missing})")
  else()
    message(STATUS "VG_PYTHON: OFF")
  endif()
  return()
endif()
if(_vg_python_missing)
  message(FATAL_ERROR "VG_PYTHON=ON: ${_vg_python_missing}")
endif()
find_package(VTK 9.1 REQUIRED COMPONENTS WrappingPythonCore Python)
include(GNUInstallDirs)
message(STATUS "VG_PYTHON: ON (vgvtk for ${Python3_EXECUTABLE}, Python ${Python3_VERSION})")

# vg_wrap_python(NAME module CLASSES c... HEADER_DIR dir LIBRARY target VTK_MODULES m...
#                [TYPES hierarchy...] [DEPENDS pymodule...]): the module's classes (one header
# each, HEADER_DIR/vg/vtk/<class>.h) through VTK's wrapper tools, as vtk_module_wrap_python does
# for a VTK module: their hierarchy (which names are classes), a wrapper source per class, the
# module's init, which imports the VTK modules and DEPENDS before registering the classes.
# Sets <NAME>_HIERARCHY (the module's own hierarchy file, for modules that build on it).
function(vg_wrap_python)
  cmake_parse_arguments(W "" "NAME;HEADER_DIR;LIBRARY" "CLASSES;VTK_MODULES;TYPES;DEPENDS"
                        ${ARGN})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${W_NAME}-wrap)
  file(MAKE_DIRECTORY ${work})
  set(types ${W_TYPES})
  set(depends "")
  foreach(m IN LISTS W_VTK_MODULES)
    get_target_property(h VTK::${m} INTERFACE_vtk_module_hierarchy)
    if(NOT h OR NOT EXISTS "${h}")
      message(FATAL_ERROR "VG_PYTHON: VTK::${m} has no wrap hierarchy file (${h})")
    endif()
    list(APPEND types "${h}")
    list(APPEND depends "vtkmodules.vtk${m}")
  endforeach()
  list(APPEND depends ${W_DEPENDS})

  # Include directories and definitions the wrapper's preprocessor needs.
  set(args ${work}/wrap.args)
  set(defs "$<TARGET_PROPERTY:${W_LIBRARY},INTERFACE_COMPILE_DEFINITIONS>")
  set(incs "$<TARGET_PROPERTY:${W_LIBRARY},INCLUDE_DIRECTORIES>")
  file(GENERATE OUTPUT ${args} CONTENT
"$<$<BOOL:${defs}>:\n-D\'$<JOIN:${defs},\'\n-D\'>\'>
$<$<BOOL:${incs}>:\n-I\'$<JOIN:${incs},\'\n-I\'>\'>\n")
  set(headers "")
  set(hier_data "")
  foreach(c IN LISTS W_CLASSES)
    list(APPEND headers ${W_HEADER_DIR}/vg/vtk/${c}.h)
    string(APPEND hier_data "${W_HEADER_DIR}/vg/vtk/${c}.h;${W_NAME}\n")
  endforeach()
  file(WRITE ${work}/hierarchy.data "${hier_data}")

  # The module's own classes' hierarchy (vgInteractorStyleTracker : vtkInteractorStyle3D, ...).
  set(hierarchy ${work}/${W_NAME}-hierarchy.txt)
  add_custom_command(OUTPUT ${hierarchy}
    COMMAND VTK::WrapHierarchy @${args} -o ${hierarchy} ${work}/hierarchy.data
    DEPENDS ${headers} ${args} ${work}/hierarchy.data VTK::WrapHierarchy
    COMMENT "Generating the wrap hierarchy of ${W_NAME}")
  set(${W_NAME}_HIERARCHY ${hierarchy} PARENT_SCOPE)

  set(type_args "")
  foreach(h IN LISTS types hierarchy)
    list(APPEND type_args --types ${h})
  endforeach()
  set(sources "")
  foreach(c IN LISTS W_CLASSES)
    set(out ${work}/${c}Python.cxx)
    add_custom_command(OUTPUT ${out}
      COMMAND VTK::WrapPython @${args} ${type_args} -o ${out} ${W_HEADER_DIR}/vg/vtk/${c}.h
      DEPENDS ${W_HEADER_DIR}/vg/vtk/${c}.h ${args} ${types} ${hierarchy} VTK::WrapPython
      IMPLICIT_DEPENDS CXX ${W_HEADER_DIR}/vg/vtk/${c}.h
      COMMENT "Generating Python wrapper sources for ${c}")
    list(APPEND sources ${out})
  endforeach()

  # The module's init: registers the classes after importing the modules they build on.
  string(REPLACE ";" "\n" init_classes "${W_CLASSES}")
  string(REPLACE ";" "\n" init_depends "${depends}")
  file(WRITE ${work}/init.data "${W_NAME}\n${init_classes}\nDEPENDS\n${init_depends}\n")
  add_custom_command(OUTPUT ${work}/${W_NAME}Init.cxx ${work}/${W_NAME}InitImpl.cxx
    COMMAND VTK::WrapPythonInit ${work}/init.data ${work}/${W_NAME}Init.cxx
            ${work}/${W_NAME}InitImpl.cxx
    DEPENDS ${work}/init.data VTK::WrapPythonInit
    COMMENT "Generating the ${W_NAME} Python module initialisation")

  add_library(${W_NAME} MODULE ${sources} ${work}/${W_NAME}Init.cxx
              ${work}/${W_NAME}InitImpl.cxx)
  # The generated sources include each header by its file name, as in VTK's own tree.
  target_include_directories(${W_NAME} PRIVATE ${W_HEADER_DIR}/vg/vtk)
  target_link_libraries(${W_NAME} PRIVATE ${W_LIBRARY} VTK::WrappingPythonCore VTK::Python
                        Python3::Module)
  # The generated code is VTK's, not ours: no -Werror on it.
  set_target_properties(${W_NAME} PROPERTIES
    PREFIX ""
    SUFFIX ".${Python3_SOABI}${CMAKE_SHARED_MODULE_SUFFIX}"
    LIBRARY_OUTPUT_DIRECTORY ${VG_PYTHON_MODULE_DIR}
    CXX_VISIBILITY_PRESET hidden
    # Installed, the module finds the plugin's libraries relative to itself.
    INSTALL_RPATH "$ORIGIN/${_vg_py_rpath}")
  install(TARGETS ${W_NAME} LIBRARY DESTINATION ${VG_PYTHON_INSTALL_DIR}
    COMPONENT VisionGraphVtkPython)
endfunction()

set(VG_PYTHON_MODULE_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
set(VG_PYTHON_INSTALL_DIR ${VTK_PYTHONPATH} CACHE STRING
    "Where vgvtk is installed, relative to the prefix (VTK's own: ${VTK_PYTHONPATH})")
file(RELATIVE_PATH _vg_py_rpath /prefix/${VG_PYTHON_INSTALL_DIR} /prefix/${CMAKE_INSTALL_LIBDIR})

# vgvtk: every public vg* VTK class of vgTrackerStyle (vgAttach.h's free functions and
# vgTrackerMath.h's are not classes; vgInteractorStyleTracker::Attach is the attach).
vg_wrap_python(NAME vgvtk LIBRARY vgTrackerStyle
  HEADER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../plugin/include
  CLASSES vgInteractorStyleTracker vgTrackerInputSource vgSceneView vgManipulator vgNavigator
          vgLaserSelector vgHeadTracker vgStatusOverlay vgPickLocators
  VTK_MODULES CommonCore CommonMath CommonDataModel CommonExecutionModel RenderingCore
              InteractionStyle)
# vgvtktesting: vgInteractionTesting's classes (the player and the checks), a module of its
# own as they are a library of their own; it imports vgvtk (the player takes its style).
vg_wrap_python(NAME vgvtktesting LIBRARY vgInteractionTesting
  HEADER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../testing/include
  CLASSES vgInteractionPlayer vgInteractionCheck
  VTK_MODULES CommonCore RenderingCore
  TYPES ${vgvtk_HIERARCHY}
  DEPENDS vgvtk)
add_dependencies(vgvtktesting vgvtk)  # its wrapping reads vgvtk's hierarchy; it imports vgvtk
# vgvtk_unittest: unittest assertions of the checks (the Python vgInteractionGTest.h).
configure_file(vgvtk_unittest.py ${VG_PYTHON_MODULE_DIR}/vgvtk_unittest.py COPYONLY)
install(FILES vgvtk_unittest.py DESTINATION ${VG_PYTHON_INSTALL_DIR}
  COMPONENT VisionGraphVtkPython)

# Tests: the module imported by the interpreter VTK's modules are built for, from the build.
if(NOT VG_BUILD_TESTS)
  return()
endif()
add_test(NAME vg_python_import_test
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/import_test.py)
set_tests_properties(vg_python_import_test PROPERTIES TIMEOUT 60 LABELS "vtk;python"
  ENVIRONMENT "PYTHONPATH=${VG_PYTHON_MODULE_DIR}")
# The installed modules, each imported alone from a fresh prefix.
add_test(NAME vg_python_install_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/install_test.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/install-test ${Python3_EXECUTABLE} ${VG_PYTHON_INSTALL_DIR})
set_tests_properties(vg_python_install_test PROPERTIES TIMEOUT 120 LABELS "vtk;python")
set(_vg_xvfb xvfb-run -a -s "-screen 0 1280x1024x24")
set(_vg_py_env "PYTHONPATH=${VG_PYTHON_MODULE_DIR};CYCLONEDDS_URI=file://${VG_DDS_CONFIG}")
# A plain Python VTK application tested with vgvtktesting and vgvtk_unittest (in-process and
# over loopback DDS), and docs/vtk.md's unittest example as written; no tracker process.
get_property(_domain GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN)
math(EXPR _next "${_domain} + 2")
set_property(GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN ${_next})
add_test(NAME vg_python_interaction_test
  COMMAND ${_vg_xvfb} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/interaction_test.py
          -v)
set_tests_properties(vg_python_interaction_test PROPERTIES
  ENVIRONMENT "${_vg_py_env};VG_TEST_DOMAIN=${_domain}")
math(EXPR _domain "${_domain} + 1")
add_test(NAME vg_python_docs_unittest_example
  COMMAND ${_vg_xvfb} ${CMAKE_CURRENT_SOURCE_DIR}/test/docs_unittest_test.sh ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/docs-unittest-example ${Python3_EXECUTABLE})
set_tests_properties(vg_python_docs_unittest_example PROPERTIES
  ENVIRONMENT "${_vg_py_env};VG_TEST_DOMAIN=${_domain}")
set_tests_properties(vg_python_interaction_test vg_python_docs_unittest_example PROPERTIES
  TIMEOUT 120 LABELS "vtk;python")

# A real vg-tracker process on the synthetic camera drives a Python application over loopback
# DDS, under Xvfb, each test on its own DDS domain (as every DDS test): tracker_test.py checks
# the numbers, vg_python_docs_example runs docs/vtk.md's script as written.
if(NOT TARGET vg-tracker)
  return()
endif()
get_property(_domain GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN)
math(EXPR _next "${_domain} + 2")
set_property(GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN ${_next})
add_test(NAME vg_python_tracker_test
  COMMAND ${_vg_xvfb} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/tracker_test.py
          --tracker $<TARGET_FILE:vg-tracker> --domain ${_domain})
math(EXPR _domain "${_domain} + 1")
add_test(NAME vg_python_docs_example
  COMMAND ${_vg_xvfb} ${CMAKE_CURRENT_SOURCE_DIR}/test/docs_example_test.sh ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/docs-example ${Python3_EXECUTABLE}
          $<TARGET_FILE:vg-tracker>)
set_tests_properties(vg_python_tracker_test vg_python_docs_example PROPERTIES
  TIMEOUT 120 LABELS "vtk;python")
set_tests_properties(vg_python_tracker_test PROPERTIES ENVIRONMENT "${_vg_py_env}")
set_tests_properties(vg_python_docs_example PROPERTIES
  ENVIRONMENT "${_vg_py_env};VG_DOMAIN=${_domain}")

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

# The wrapped classes: every public vg* VTK class (vgAttach.h's free functions and
# vgTrackerMath.h's are not classes; vgInteractorStyleTracker::Attach is the attach).
set(_vg_py_classes vgInteractorStyleTracker vgTrackerInputSource vgSceneView vgManipulator
    vgNavigator vgLaserSelector vgHeadTracker vgStatusOverlay vgPickLocators)
set(_vg_py_include ${CMAKE_CURRENT_SOURCE_DIR}/../plugin/include)
set(_vg_py_work ${CMAKE_CURRENT_BINARY_DIR}/wrap)
file(MAKE_DIRECTORY ${_vg_py_work})

# The VTK modules the classes derive from or take: their hierarchy files tell the wrapper
# which names are VTK classes.
set(_vg_py_vtk_modules CommonCore CommonMath CommonDataModel CommonExecutionModel
    RenderingCore InteractionStyle)
set(_vg_py_types "")
set(_vg_py_depends "")
foreach(m IN LISTS _vg_py_vtk_modules)
  get_target_property(_h VTK::${m} INTERFACE_vtk_module_hierarchy)
  if(NOT _h OR NOT EXISTS "${_h}")
    message(FATAL_ERROR "VG_PYTHON: VTK::${m} has no wrap hierarchy file (${_h})")
  endif()
  list(APPEND _vg_py_types "${_h}")
  list(APPEND _vg_py_depends "vtkmodules.vtk${m}")
endforeach()

# Include directories and definitions the wrapper's preprocessor needs.
set(_vg_py_args ${_vg_py_work}/wrap.args)
set(_vg_py_defs "$<TARGET_PROPERTY:vgTrackerStyle,INTERFACE_COMPILE_DEFINITIONS>")
set(_vg_py_incs "$<TARGET_PROPERTY:vgTrackerStyle,INCLUDE_DIRECTORIES>")
file(GENERATE OUTPUT ${_vg_py_args} CONTENT
"$<$<BOOL:${_vg_py_defs}>:\n-D\'$<JOIN:${_vg_py_defs},\'\n-D\'>\'>
$<$<BOOL:${_vg_py_incs}>:\n-I\'$<JOIN:${_vg_py_incs},\'\n-I\'>\'>\n")
set(_vg_py_headers "")
set(_vg_py_hier_data "")
foreach(c IN LISTS _vg_py_classes)
  list(APPEND _vg_py_headers ${_vg_py_include}/vg/vtk/${c}.h)
  string(APPEND _vg_py_hier_data "${_vg_py_include}/vg/vtk/${c}.h;vgvtk\n")
endforeach()
file(WRITE ${_vg_py_work}/hierarchy.data "${_vg_py_hier_data}")

# Our own classes' hierarchy (vgInteractorStyleTracker : vtkInteractorStyle3D, ...).
set(_vg_py_hierarchy ${_vg_py_work}/vgvtk-hierarchy.txt)
add_custom_command(OUTPUT ${_vg_py_hierarchy}
  COMMAND VTK::WrapHierarchy @${_vg_py_args} -o ${_vg_py_hierarchy} ${_vg_py_work}/hierarchy.data
  DEPENDS ${_vg_py_headers} ${_vg_py_args} ${_vg_py_work}/hierarchy.data VTK::WrapHierarchy
  COMMENT "Generating the wrap hierarchy of the vg classes")

set(_vg_py_type_args "")
foreach(h IN LISTS _vg_py_types _vg_py_hierarchy)
  list(APPEND _vg_py_type_args --types ${h})
endforeach()
set(_vg_py_sources "")
foreach(c IN LISTS _vg_py_classes)
  set(out ${_vg_py_work}/${c}Python.cxx)
  add_custom_command(OUTPUT ${out}
    COMMAND VTK::WrapPython @${_vg_py_args} ${_vg_py_type_args} -o ${out}
            ${_vg_py_include}/vg/vtk/${c}.h
    DEPENDS ${_vg_py_include}/vg/vtk/${c}.h ${_vg_py_args} ${_vg_py_hierarchy} VTK::WrapPython
    IMPLICIT_DEPENDS CXX ${_vg_py_include}/vg/vtk/${c}.h
    COMMENT "Generating Python wrapper sources for ${c}")
  list(APPEND _vg_py_sources ${out})
endforeach()

# The module's init: registers the classes after importing the VTK modules they build on.
string(REPLACE ";" "\n" _vg_py_init_classes "${_vg_py_classes}")
string(REPLACE ";" "\n" _vg_py_init_depends "${_vg_py_depends}")
file(WRITE ${_vg_py_work}/init.data
  "vgvtk\n${_vg_py_init_classes}\nDEPENDS\n${_vg_py_init_depends}\n")
add_custom_command(OUTPUT ${_vg_py_work}/vgvtkInit.cxx ${_vg_py_work}/vgvtkInitImpl.cxx
  COMMAND VTK::WrapPythonInit ${_vg_py_work}/init.data ${_vg_py_work}/vgvtkInit.cxx
          ${_vg_py_work}/vgvtkInitImpl.cxx
  DEPENDS ${_vg_py_work}/init.data VTK::WrapPythonInit
  COMMENT "Generating the vgvtk Python module initialisation")

add_library(vgvtk MODULE ${_vg_py_sources} ${_vg_py_work}/vgvtkInit.cxx
            ${_vg_py_work}/vgvtkInitImpl.cxx)
# The generated sources include each header by its file name, as in VTK's own tree.
target_include_directories(vgvtk PRIVATE ${_vg_py_include}/vg/vtk)
target_link_libraries(vgvtk PRIVATE vgTrackerStyle VTK::WrappingPythonCore VTK::Python
                      Python3::Module)
# The generated code is VTK's, not ours: no -Werror on it.
set(VG_PYTHON_MODULE_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
set_target_properties(vgvtk PROPERTIES
  PREFIX ""
  SUFFIX ".${Python3_SOABI}${CMAKE_SHARED_MODULE_SUFFIX}"
  LIBRARY_OUTPUT_DIRECTORY ${VG_PYTHON_MODULE_DIR}
  CXX_VISIBILITY_PRESET hidden)

set(VG_PYTHON_INSTALL_DIR ${VTK_PYTHONPATH} CACHE STRING
    "Where vgvtk is installed, relative to the prefix (VTK's own: ${VTK_PYTHONPATH})")
# Installed, the module finds libvgTrackerStyle relative to itself.
file(RELATIVE_PATH _vg_py_rpath /prefix/${VG_PYTHON_INSTALL_DIR} /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(vgvtk PROPERTIES INSTALL_RPATH "$ORIGIN/${_vg_py_rpath}")
install(TARGETS vgvtk LIBRARY DESTINATION ${VG_PYTHON_INSTALL_DIR}
  COMPONENT VisionGraphVtkPython)

# Tests: the module imported by the interpreter VTK's modules are built for, from the build.
if(NOT VG_BUILD_TESTS)
  return()
endif()
add_test(NAME vg_python_import_test
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/import_test.py)
set_tests_properties(vg_python_import_test PROPERTIES TIMEOUT 60 LABELS "vtk;python"
  ENVIRONMENT "PYTHONPATH=${VG_PYTHON_MODULE_DIR}")
# A real vg-tracker process on the synthetic camera drives a Python application over loopback
# DDS, under Xvfb, each test on its own DDS domain (as every DDS test): tracker_test.py checks
# the numbers, vg_python_docs_example runs docs/vtk.md's script as written.
if(NOT TARGET vg-tracker)
  return()
endif()
set(_vg_xvfb xvfb-run -a -s "-screen 0 1280x1024x24")
set(_vg_py_env "PYTHONPATH=${VG_PYTHON_MODULE_DIR};CYCLONEDDS_URI=file://${VG_DDS_CONFIG}")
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

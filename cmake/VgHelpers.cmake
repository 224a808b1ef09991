# Shared build helpers for Vision Graph modules.

# Warnings for our own code (third-party headers come in as SYSTEM through imported targets).
function(vg_set_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                              -Woverloaded-virtual -Wnull-dereference -Wformat=2>)
  if(VG_WERROR)
    target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
  endif()
endfunction()

if(VG_SANITIZER)
  string(REPLACE ";" "," _vg_san "${VG_SANITIZER}")
  add_compile_options(-fsanitize=${_vg_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_vg_san})
endif()

# vg_add_library(name [STATIC|SHARED] SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# The module's public headers live in <module>/include/vg/<module>/.
function(vg_add_library name)
  cmake_parse_arguments(A "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${name} STATIC ${A_SOURCES})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_link_libraries(${name} PUBLIC ${A_PUBLIC_LIBS} PRIVATE ${A_PRIVATE_LIBS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  vg_set_warnings(${name})
endfunction()

# vg_add_gtest(name SOURCES ... LIBS ... [LABELS ...] [TIMEOUT s] [XVFB])
# One CTest test per test binary. Each binary gets its own DDS domain id (VG_TEST_DOMAIN)
# so tests running in parallel never see each other's samples, and every test runs with the
# project's loopback DDS configuration. VG_SHARED_DIR points at ../shared when it exists
# (tests skip with a message when it does not).
set_property(GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN 10)
get_filename_component(VG_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)
function(vg_add_gtest name)
  cmake_parse_arguments(A "XVFB" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT VG_BUILD_TESTS)
    return()
  endif()
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  # Helpers every test may use (vg/testing/*.hpp), header-only.
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
  vg_set_warnings(${name})
  get_property(domain GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN)
  math(EXPR next "${domain} + 1")
  set_property(GLOBAL PROPERTY VG_NEXT_TEST_DOMAIN ${next})
  if(A_XVFB)
    add_test(NAME ${name} COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES
    TIMEOUT ${A_TIMEOUT}
    LABELS "${A_LABELS}"
    ENVIRONMENT "CYCLONEDDS_URI=file://${VG_DDS_CONFIG};VG_TEST_DOMAIN=${domain};VG_SHARED_DIR=${VG_SHARED_DIR};VG_SOURCE_DIR=${CMAKE_SOURCE_DIR};VG_BINARY_DIR=${CMAKE_BINARY_DIR}")
  target_compile_definitions(${name} PRIVATE VG_TEST_DOMAIN_DEFAULT=${domain})
endfunction()

# vg_add_bench(name SOURCES ... LIBS ...): a Google Benchmark program (not a test).
function(vg_add_bench name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT VG_BUILD_BENCH)
    return()
  endif()
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS} benchmark::benchmark)
  vg_set_warnings(${name})
endfunction()

# vg_add_fuzz(name SOURCES ... LIBS ... [COVER targets...]): a libFuzzer target, built only
# with VG_BUILD_FUZZ and clang (scripts/fuzz-smoke.sh). COVER: the project libraries whose own
# code libFuzzer should see the coverage of (compiled with -fsanitize=fuzzer-no-link).
function(vg_add_fuzz name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS;COVER" ${ARGN})
  if(NOT VG_BUILD_FUZZ)
    return()
  endif()
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(STATUS "${name}: VG_BUILD_FUZZ needs clang; skipped with ${CMAKE_CXX_COMPILER_ID}")
    return()
  endif()
  foreach(lib ${A_COVER})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS})
  # Helpers every fuzz target may use (vg/fuzzing/*.hpp), header-only.
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/fuzz_support)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address)
  vg_set_warnings(${name})
endfunction()

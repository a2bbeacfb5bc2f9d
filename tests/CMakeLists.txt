find_package(GTest REQUIRED)
include(GoogleTest)

# Each test folder's files share one precompiled header (GoogleTest and the module's umbrella
# header): parsing them took a fifth of each optimal-control test file's compile time.
option(CT_TEST_PCH "Share a precompiled header between the test files of a folder" ON)
# g++ 12 loses the headers' `#pragma GCC diagnostic` regions (and their system-header status)
# in a precompiled header: the odeint adapter's silenced false positives (uninitialised
# fixed-size state copies, Eigen's aligned_free) would then flood every test file. The library
# sources, compiled without the header, keep these warnings.
set(CT_TEST_PCH_FLAGS -Winvalid-pch)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND CT_TEST_PCH_FLAGS -Wno-uninitialized -Wno-maybe-uninitialized -Wno-use-after-free)
endif()

# ct_add_test_pch(<name> HEADERS ... LIBS ...): the precompiled header that ct_add_test's PCH
# argument reuses; it is built with the same flags and libraries as the tests that reuse it.
function(ct_add_test_pch name)
  cmake_parse_arguments(ARG "" "" "HEADERS;LIBS" ${ARGN})
  if(NOT CT_TEST_PCH)
    return()
  endif()
  add_library(${name} OBJECT ${PROJECT_SOURCE_DIR}/tests/common/PchAnchor.cpp)
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARG_LIBS})
  target_precompile_headers(${name} PRIVATE ${ARG_HEADERS})
  ct_set_warnings(${name})
endfunction()

# ct_add_test(<name> <source> [LABELS ...] [LIBS ...] [PCH <pch target>]): one GoogleTest
# executable per test file. A file that must define macros before Eigen is included (the Eigen
# malloc counter) cannot take a precompiled header.
function(ct_add_test name source)
  cmake_parse_arguments(ARG "" "PCH" "LABELS;LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARG_LIBS})
  ct_set_warnings(${name})
  if(ARG_PCH AND CT_TEST_PCH)
    target_precompile_headers(${name} REUSE_FROM ${ARG_PCH})
    target_compile_options(${name} PRIVATE ${CT_TEST_PCH_FLAGS})
  endif()
  # gtest_discover_tests flattens PROPERTIES into one list, so each test gets a single label.
  set(label unit)
  if(ARG_LABELS)
    list(GET ARG_LABELS 0 label)
  endif()
  # Generated code is cached in the build tree, never in the user's ~/.cache/ct.
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS ${label} ENVIRONMENT "CT_CACHE_DIR=${CMAKE_BINARY_DIR}/Testing/jit-cache"
    DISCOVERY_TIMEOUT 60)
endfunction()

# Which test folders to build; CI's sanitizer stage narrows this when time is short.
set(CT_TEST_MODULES "core;optcon;rbd;models;downstream" CACHE STRING
    "Test folders to build (core, optcon, rbd, models, downstream)")
foreach(module core optcon rbd models)
  if(module IN_LIST CT_TEST_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()

if("downstream" IN_LIST CT_TEST_MODULES)
  # The installed package works for a separate project: install into a fresh prefix, then configure,
  # build and run tests/downstream against it.
  add_test(NAME downstream_find_package
    COMMAND ${CMAKE_COMMAND}
      -DCT_BUILD_DIR=${PROJECT_BINARY_DIR}
      -DCT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream
      -DGENERATOR=${CMAKE_GENERATOR}
      -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DCXX_FLAGS=${CMAKE_CXX_FLAGS}
      -DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/RunDownstream.cmake)
  set_tests_properties(downstream_find_package PROPERTIES LABELS "integration;downstream" TIMEOUT 600)
endif()

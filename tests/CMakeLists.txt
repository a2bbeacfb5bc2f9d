find_package(GTest REQUIRED)
include(GoogleTest)

# ct_add_test(<name> <source> [LABELS ...] [LIBS ...]): one GoogleTest executable per test file.
function(ct_add_test name source)
  cmake_parse_arguments(ARG "" "" "LABELS;LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARG_LIBS})
  ct_set_warnings(${name})
  # gtest_discover_tests flattens PROPERTIES into one list, so each test gets a single label.
  set(label unit)
  if(ARG_LABELS)
    list(GET ARG_LABELS 0 label)
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS ${label}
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

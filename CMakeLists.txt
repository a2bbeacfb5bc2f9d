cmake_minimum_required(VERSION 3.16)
project(ct VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Control Toolbox: modelling, control, estimation, trajectory optimisation and NMPC")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build ct libraries as shared libraries" ON)
option(CT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CT_BUILD_EXAMPLES "Build the examples" ON)
option(CT_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(CT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(CT_WITH_IPOPT "Build the Ipopt NLP solver (coinor-libipopt-dev)" ON)
option(CT_WITH_NLOPT "Build the NLopt NLP solver (libnlopt-cxx-dev)" ON)
option(CT_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang; the asan preset does)" OFF)
option(CT_NATIVE_ARCH "Compile ct and its users for this machine's CPU (-march=native)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(ctWarnings)
include(ctDependencies)
include(ctCodegen)
include(ctModule)

set(CT_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/ct")
# The installed libraries find each other next to themselves, wherever the prefix is.
set(CMAKE_INSTALL_RPATH "$ORIGIN")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

add_subdirectory(ct_core)
add_subdirectory(ct_optcon)
add_subdirectory(ct_rbd)
add_subdirectory(ct_models)

# ct::ct is the umbrella target: it links every module built so far.
add_library(ct_all INTERFACE)
set_target_properties(ct_all PROPERTIES EXPORT_NAME ct)
target_link_libraries(ct_all INTERFACE ct_core ct_optcon ct_rbd ct_models)
add_library(ct::ct ALIAS ct_all)
install(TARGETS ct_all EXPORT ctTargets)

include(ctPackaging)

if(CT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(CT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(CT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CT_BUILD_FUZZERS needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Coverage feedback from the libraries the targets call (the tests stay uninstrumented).
  foreach(lib ct_core ct_optcon ct_rbd)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  add_subdirectory(fuzz)
endif()

find_package(benchmark REQUIRED)

# ct_add_benchmark(<name> <source> [LIBS ...]): one Google Benchmark executable per hot path.
# Run: build/release/benchmarks/<name> --benchmark_repetitions=10 --benchmark_format=json
function(ct_add_benchmark name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${ARG_LIBS})
  ct_set_warnings(${name})
endfunction()

ct_add_benchmark(bench_integrators core/IntegratorBenchmark.cpp LIBS ct::core)
ct_add_benchmark(bench_derivatives core/DerivativesBenchmark.cpp LIBS ct::core)
ct_add_benchmark(bench_riccati optcon/RiccatiBenchmark.cpp LIBS ct::optcon)
ct_add_benchmark(bench_riccati_ipm optcon/RiccatiIPMBenchmark.cpp LIBS ct::optcon)
# The solver instantiations shared with the tests (built here when the tests are off).
if(NOT TARGET ct_optcon_test_support)
  add_library(ct_optcon_test_support STATIC
    ${PROJECT_SOURCE_DIR}/tests/optcon/nloc/SolverInstantiations.cpp
    ${PROJECT_SOURCE_DIR}/tests/optcon/dms/DmsInstantiations.cpp)
  target_link_libraries(ct_optcon_test_support PUBLIC ct::optcon)
endif()
ct_add_benchmark(bench_nlocp optcon/NLOptConBenchmark.cpp LIBS ct_optcon_test_support)
ct_add_benchmark(bench_dms optcon/DmsBenchmark.cpp LIBS ct_optcon_test_support)

# Rigid-body dynamics, with Orocos KDL as the baseline (a test-only dependency, as in tests/rbd).
find_package(orocos_kdl REQUIRED CONFIG)
find_package(urdfdom REQUIRED CONFIG)
ct_add_benchmark(bench_rbd_algorithms rbd/RbdAlgorithmsBenchmark.cpp
  LIBS ct::models ${orocos_kdl_LIBRARIES} urdfdom::urdfdom_model)
target_include_directories(bench_rbd_algorithms PRIVATE ${orocos_kdl_INCLUDE_DIRS})
ct_add_benchmark(bench_rbd_derivatives rbd/RbdDerivativesBenchmark.cpp LIBS ct::models)

# MPC cycle rates.
ct_add_benchmark(bench_mpc mpc/MpcBenchmark.cpp LIBS ct_optcon_test_support ct::models)

set(OPTCON_TESTS
  common/ConfigFileTest
  costfunction/CostFunctionTest
  costfunction/CostFunctionLoaderTest
  constraint/ConstraintTest
  constraint/ConstraintContainerTest
  lqr/RiccatiEquationsTest
  lq/GNRiccatiSolverTest
  lq/SmallMatrixKernelsTest
  lq/RiccatiIPMSolverTest
  lq/RiccatiIPMNoAllocationTest
  nloc/NLOptConSolverTest
  nloc/LQConvergenceTest
  nloc/NLOptConSettingsTest
  nloc/NoAllocationTest
  nloc/QuadrotorTest
  nloc/GoldenLogTest
  nloc/FailureTest
  nloc/ChangeProblemTest
  nloc/UnstableSystemTest
  nloc/LQSolverInterfaceTest
  nloc/MeritWeightTest
  nloc/LineSearchTest
  nloc/ConstrainedSolverTest
  nloc/SoftConstraintTest
  mpc/MpcTest
  mpc/MpcQuadrotorTest
  nlp/NlpSolverTest
  dms/DmsSolverTest
  dms/DmsDerivativesTest
  dms/DmsMpcTest)
# The fixed-size code the tests share (the pendulum's solvers), compiled once. The quadrotor tests
# use the dynamic-size solver of libct_optcon.
add_library(ct_optcon_test_support STATIC nloc/SolverInstantiations.cpp dms/DmsInstantiations.cpp)
target_link_libraries(ct_optcon_test_support PUBLIC ct::optcon)
ct_set_warnings(ct_optcon_test_support)

ct_add_test_pch(optcon_test_pch HEADERS <gtest/gtest.h> <ct/optcon/optcon.h>
  LIBS ct_optcon_test_support)
foreach(test ${OPTCON_TESTS})
  get_filename_component(name ${test} NAME)
  set(pch PCH optcon_test_pch)
  if(name STREQUAL "RiccatiIPMNoAllocationTest")
    set(pch "")  # includes the Eigen malloc counter first
  endif()
  ct_add_test(optcon_${name} ${test}.cpp LIBS ct_optcon_test_support ${pch})
endforeach()

# Multi-threaded solver iterations, also run under ThreadSanitizer (.ci/run).
ct_add_test(optcon_MultiThreadTest nloc/MultiThreadTest.cpp LABELS tsan LIBS ct_optcon_test_support
  PCH optcon_test_pch)
ct_add_test(optcon_DmsThreadsTest dms/DmsThreadsTest.cpp LABELS tsan LIBS ct_optcon_test_support
  PCH optcon_test_pch)
ct_add_test(optcon_ParallelForTest nloc/ParallelForTest.cpp LABELS tsan LIBS ct::optcon)

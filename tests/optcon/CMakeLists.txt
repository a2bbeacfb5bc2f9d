set(OPTCON_TESTS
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
# The solver instantiations the tests share, compiled once: the pendulum's and the quadrotor's.
add_library(ct_optcon_test_pendulum STATIC nloc/SolverInstantiations.cpp dms/DmsInstantiations.cpp)
target_link_libraries(ct_optcon_test_pendulum PUBLIC ct::optcon)
add_library(ct_optcon_test_support STATIC nloc/SolverInstantiationsQuadrotor.cpp)
target_link_libraries(ct_optcon_test_support PUBLIC ct_optcon_test_pendulum)
ct_set_warnings(ct_optcon_test_pendulum)
ct_set_warnings(ct_optcon_test_support)

foreach(test ${OPTCON_TESTS})
  get_filename_component(name ${test} NAME)
  ct_add_test(optcon_${name} ${test}.cpp LIBS ct_optcon_test_support)
endforeach()

# Multi-threaded solver iterations, also run under ThreadSanitizer (.ci/run).
ct_add_test(optcon_MultiThreadTest nloc/MultiThreadTest.cpp LABELS tsan LIBS ct_optcon_test_pendulum)
ct_add_test(optcon_DmsThreadsTest dms/DmsThreadsTest.cpp LABELS tsan LIBS ct_optcon_test_pendulum)

set(OPTCON_TESTS
  costfunction/CostFunctionTest
  lqr/RiccatiEquationsTest
  lq/GNRiccatiSolverTest
  nloc/NLOptConSolverTest
  nloc/LQConvergenceTest
  nloc/NLOptConSettingsTest
  nloc/NoAllocationTest)
foreach(test ${OPTCON_TESTS})
  get_filename_component(name ${test} NAME)
  ct_add_test(optcon_${name} ${test}.cpp LIBS ct::optcon)
endforeach()

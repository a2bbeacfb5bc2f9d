set(CORE_TESTS
  types/DiscreteArrayTest
  types/DiscreteTrajectoryTest
  types/TrajectoryCsvWriterTest
  systems/SecondOrderSystemTest
  systems/LinearSystemsTest
  systems/SystemDiscretizerTest
  control/ConstantControllerTest
  control/StateFeedbackControllerTest
  control/PIDControllerTest
  integration/IntegratorAccuracyTest
  integration/IntegratorAdaptiveTest
  integration/SymplecticIntegratorTest
  integration/IntegratorInputTest
  integration/IntegratorDynamicSizeTest
  derivatives/DerivativesEnginesTest
  derivatives/ExpressionGraphTest
  derivatives/DerivativesCodegenTest
  linearization/LinearizersTest
  sensitivity/SensitivityApproximationTest
  sensitivity/SensitivityIntegratorTest)
foreach(test ${CORE_TESTS})
  get_filename_component(name ${test} NAME)
  ct_add_test(core_${name} ${test}.cpp LIBS ct::core)
endforeach()

ct_add_test(core_ControlSimulatorTest simulation/ControlSimulatorTest.cpp LABELS tsan LIBS ct::core)

set(CORE_TESTS
  common/SmallProductsTest
  types/DiscreteArrayTest
  types/DiscreteTrajectoryTest
  types/TrajectoryCsvWriterTest
  systems/SecondOrderSystemTest
  systems/LinearSystemsTest
  systems/DynamicSizeSystemTest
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
  derivatives/ReferenceFunctionsTest
  derivatives/EnginesAgreeTest
  derivatives/JitCacheTest
  linearization/LinearizersTest
  sensitivity/SensitivityApproximationTest
  sensitivity/SensitivityIntegratorTest)
ct_add_test_pch(core_test_pch HEADERS <gtest/gtest.h> <ct/core/core.h> LIBS ct::core)
foreach(test ${CORE_TESTS})
  get_filename_component(name ${test} NAME)
  set(pch PCH core_test_pch)
  if(name STREQUAL "SensitivityApproximationTest")
    set(pch "")  # includes the Eigen malloc counter first
  endif()
  ct_add_test(core_${name} ${test}.cpp LIBS ct::core ${pch})
endforeach()

ct_add_test(core_ControlSimulatorTest simulation/ControlSimulatorTest.cpp LABELS tsan LIBS ct::core
  PCH core_test_pch)

# Ahead-of-time derivative code, generated while building (ct_generate_code).
add_executable(ct_test_aot_generator derivatives/aot/Generator.cpp)
target_link_libraries(ct_test_aot_generator PRIVATE ct::core)
ct_add_test(core_AotCodegenTest derivatives/aot/AotCodegenTest.cpp LIBS ct::core)
ct_generate_code(core_AotCodegenTest GENERATOR ct_test_aot_generator NAME ct_aot_test)

ct_add_test(models_ModelsTest ModelsTest.cpp LIBS ct::models)
ct_add_test(models_HyQStandingTest HyQStandingTest.cpp LIBS ct::models)
ct_add_test(models_HyQGeneratedTest HyQGeneratedTest.cpp LIBS ct::models)
ct_add_test(models_HyQNmpcTest HyQNmpcTest.cpp LIBS ct::models)
ct_add_test(models_HyQConstraintsTest HyQConstraintsTest.cpp LIBS ct::models)
# The original toolbox's tutorial lines compile against ct (with the pendulum's solver size of the
# optimal-control tests, compiled once there).
if(TARGET ct_optcon_test_support)
  ct_add_test(models_OriginalApiTest OriginalApiTest.cpp LIBS ct::models ct_optcon_test_support)
endif()

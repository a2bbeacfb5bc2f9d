ct_add_test(models_ModelsTest ModelsTest.cpp LIBS ct::models)
ct_add_test(models_HyQStandingTest HyQStandingTest.cpp LIBS ct::models)
ct_add_test(models_HyQGeneratedTest HyQGeneratedTest.cpp LIBS ct::models)
ct_add_test(models_HyQNmpcTest HyQNmpcTest.cpp LIBS ct::models)

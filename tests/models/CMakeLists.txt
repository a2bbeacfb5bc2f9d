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

# A user's file that includes ct/models/HyQ.h sees the extern declarations of the rigid-body
# algorithms and of the dynamic-size Riccati solver: its object file calls the libraries'
# instances and defines none of them.
add_library(models_extern_instances_probe OBJECT ExternInstancesProbe.cpp)
target_link_libraries(models_extern_instances_probe PRIVATE ct::models)
ct_set_warnings(models_extern_instances_probe)
add_test(NAME models_ExternInstancesReachUsers
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJECT=$<TARGET_OBJECTS:models_extern_instances_probe>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckExternInstances.cmake)
set_tests_properties(models_ExternInstancesReachUsers PROPERTIES LABELS unit)

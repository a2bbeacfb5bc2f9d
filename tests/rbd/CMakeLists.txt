find_package(orocos_kdl REQUIRED CONFIG)
find_package(urdfdom REQUIRED CONFIG)

# The test robots' URDF files, read at run time.
set(CT_RBD_TEST_URDF_DIR ${CMAKE_CURRENT_SOURCE_DIR}/urdf)

set(RBD_TESTS
  spatial/SpatialAlgebraTest
  model/UrdfParserTest
  model/UrdfHostileTest
  algorithm/KdlOracleTest
  algorithm/IdentitiesTest
  algorithm/FloatingBaseTest
  systems/FDSystemsTest
  contact/EEContactModelTest
  control/ControllersTest
  costfunction/TaskspaceTermsTest
  codegen/GeneratedDynamicsTest)
foreach(test ${RBD_TESTS})
  get_filename_component(name ${test} NAME)
  ct_add_test(rbd_${name} ${test}.cpp LIBS ct::rbd)
  target_compile_definitions(rbd_${name} PRIVATE CT_RBD_TEST_URDF_DIR="${CT_RBD_TEST_URDF_DIR}"
    CT_MODELS_URDF_DIR="${PROJECT_SOURCE_DIR}/ct_models/urdf")
endforeach()
target_include_directories(rbd_KdlOracleTest PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(rbd_KdlOracleTest PRIVATE ${orocos_kdl_LIBRARIES} urdfdom::urdfdom_model)

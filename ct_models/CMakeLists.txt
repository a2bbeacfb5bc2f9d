ct_add_module(models src/ModelPaths.cpp src/HyQGenerated.cpp src/HyQNmpc.cpp src/HyQClosedLoop.cpp
  src/HyQFrictionCone.cpp)
target_link_libraries(ct_models PUBLIC ct_rbd)
set(CT_MODELS_URDF_INSTALL_DIR ${CMAKE_INSTALL_FULL_DATADIR}/ct/urdf)
target_compile_definitions(ct_models PRIVATE
  CT_MODELS_URDF_INSTALL_DIR="${CT_MODELS_URDF_INSTALL_DIR}"
  CT_MODELS_URDF_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/urdf")
install(DIRECTORY urdf/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ct/urdf)

# HyQ's robot code, generated while ct builds and compiled into ct_models (never committed).
add_executable(ct_models_codegen generator/GenerateModelCode.cpp)
target_link_libraries(ct_models_codegen PRIVATE ct_rbd)
target_include_directories(ct_models_codegen PRIVATE include)
ct_set_warnings(ct_models_codegen)
# The generator runs once per build for under a second; at -O3 it took 110 s to compile, at -O1
# 13 s (the code it writes is compiled with the library's own flags).
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  target_compile_options(ct_models_codegen PRIVATE -O1)
endif()
set(hyq_urdf ${CMAKE_CURRENT_SOURCE_DIR}/urdf/hyq.urdf)
ct_generate_code(ct_models GENERATOR ct_models_codegen NAME ct_models_hyq_fd ARGS ${hyq_urdf} hyq_fd)
ct_generate_code(ct_models GENERATOR ct_models_codegen NAME ct_models_hyq_contact ARGS ${hyq_urdf} hyq_contact)
ct_generate_code(ct_models GENERATOR ct_models_codegen NAME ct_models_hyq_aba ARGS ${hyq_urdf} aba)
ct_generate_code(ct_models GENERATOR ct_models_codegen NAME ct_models_hyq_rnea ARGS ${hyq_urdf} rnea)

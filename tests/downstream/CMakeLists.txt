cmake_minimum_required(VERSION 3.16)
project(ct_downstream LANGUAGES C CXX)

find_package(ct CONFIG REQUIRED)

add_executable(downstream_app main.cpp)
target_link_libraries(downstream_app PRIVATE ct::core)

# Derivative code generated at build time through the exported CMake helper.
add_executable(downstream_generator generator.cpp)
target_link_libraries(downstream_generator PRIVATE ct::core)
add_executable(downstream_codegen codegen_main.c)
ct_generate_code(downstream_codegen GENERATOR downstream_generator NAME pendulum_derivatives)
target_link_libraries(downstream_codegen PRIVATE m)

# Rigid-body dynamics from URDF.
add_executable(downstream_rbd rbd_main.cpp)
target_link_libraries(downstream_rbd PRIVATE ct::rbd)

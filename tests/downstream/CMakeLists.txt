cmake_minimum_required(VERSION 3.16)
project(ct_downstream LANGUAGES CXX)

find_package(ct CONFIG REQUIRED)

add_executable(downstream_app main.cpp)
target_link_libraries(downstream_app PRIVATE ct::core)

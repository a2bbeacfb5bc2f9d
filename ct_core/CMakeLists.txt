add_library(ct_core
  src/Instantiations.cpp
  src/TrajectoryCsvWriter.cpp
  src/codegen/ExpressionGraph.cpp
  src/codegen/ADCGScalar.cpp
  src/codegen/GraphDerivatives.cpp
  src/codegen/CodeEmitter.cpp
  src/codegen/JitCompiler.cpp)
add_library(ct::core ALIAS ct_core)
set_target_properties(ct_core PROPERTIES
  EXPORT_NAME core
  OUTPUT_NAME ct_core
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_features(ct_core PUBLIC cxx_std_17)
target_include_directories(ct_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ct_core PUBLIC Eigen3::Eigen Boost::headers Threads::Threads PRIVATE ${CMAKE_DL_LIBS})
ct_set_warnings(ct_core)

install(TARGETS ct_core EXPORT ctTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

ct_add_module(core
  src/Instantiations.cpp
  src/ReadFile.cpp
  src/TrajectoryCsvWriter.cpp
  src/codegen/ExpressionGraph.cpp
  src/codegen/ADCGScalar.cpp
  src/codegen/GraphDerivatives.cpp
  src/codegen/CodeEmitter.cpp
  src/codegen/JitCompiler.cpp)
target_link_libraries(ct_core PUBLIC Eigen3::Eigen Boost::headers Threads::Threads PRIVATE ${CMAKE_DL_LIBS})

find_package(LAPACK REQUIRED)

add_library(ct_optcon
  src/Instantiations.cpp
  src/common/ConfigFile.cpp
  src/lqr/OrderedSchur.cpp
  src/nloc/NLOptConSettings.cpp
  src/nloc/SolverStatus.cpp)
add_library(ct::optcon ALIAS ct_optcon)
set_target_properties(ct_optcon PROPERTIES
  EXPORT_NAME optcon
  OUTPUT_NAME ct_optcon
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_features(ct_optcon PUBLIC cxx_std_17)
target_include_directories(ct_optcon PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ct_optcon PUBLIC ct_core PRIVATE ${LAPACK_LIBRARIES})
ct_set_warnings(ct_optcon)

install(TARGETS ct_optcon EXPORT ctTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

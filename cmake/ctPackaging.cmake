include(CMakePackageConfigHelpers)

install(EXPORT ctTargets NAMESPACE ct:: DESTINATION ${CT_INSTALL_CMAKEDIR})

configure_package_config_file(
  ${CMAKE_CURRENT_SOURCE_DIR}/cmake/ctConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ctConfig.cmake
  INSTALL_DESTINATION ${CT_INSTALL_CMAKEDIR})
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/ctConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/cmake/ctCodegen.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/ctConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/ctConfigVersion.cmake
  DESTINATION ${CT_INSTALL_CMAKEDIR})

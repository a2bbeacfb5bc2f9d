# ct_add_module(<module> <source>...): the library ct_<module> (alias and export name
# ct::<module>) with the module's include/ folder, warnings, a versioned soname and its install
# rules. Link its dependencies with target_link_libraries afterwards.
function(ct_add_module module)
  set(target ct_${module})
  add_library(${target} ${ARGN})
  add_library(ct::${module} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${module}
    OUTPUT_NAME ${target}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  ct_set_warnings(${target})
  if(CT_NATIVE_ARCH)
    # Public, so that code linking ct gets it too: Eigen's vector width and alignment are part of
    # the ABI of every function that takes an Eigen object.
    target_compile_options(${target} PUBLIC -march=native)
  endif()
  install(TARGETS ${target} EXPORT ctTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# ct_generate_code(<target> GENERATOR <executable> NAME <name> [ARGS <arg>...])
#
# Runs <executable> <name> <folder> [ARGS] at build time. The generator calls
# DerivativesCodegen::generateCode(name, folder), which writes <name>.h and <name>.c; the .c is
# compiled into <target>, and the folder is added to its include path. The generated code is a
# build product: it is never committed.
function(ct_generate_code target)
  cmake_parse_arguments(ARG "" "GENERATOR;NAME" "ARGS" ${ARGN})
  if(NOT ARG_GENERATOR OR NOT ARG_NAME)
    message(FATAL_ERROR "ct_generate_code(${target}): GENERATOR and NAME are required")
  endif()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/ct_generated/${ARG_NAME})
  add_custom_command(
    OUTPUT ${out}/${ARG_NAME}.c ${out}/${ARG_NAME}.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out}
    COMMAND ${ARG_GENERATOR} ${ARG_NAME} ${out} ${ARG_ARGS}
    DEPENDS ${ARG_GENERATOR}
    COMMENT "ct: generating derivative code ${ARG_NAME}"
    VERBATIM)
  set_source_files_properties(${out}/${ARG_NAME}.c PROPERTIES LANGUAGE C GENERATED TRUE)
  target_sources(${target} PRIVATE ${out}/${ARG_NAME}.c)
  target_include_directories(${target} PRIVATE ${out})
endfunction()

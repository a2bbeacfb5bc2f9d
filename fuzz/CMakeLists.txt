# libFuzzer targets (clang only): the settings reader, the cost-function loader and the URDF
# parser. scripts/fuzz runs each for a bounded time on its seed corpus (fuzz/corpus/<name>).
function(ct_add_fuzzer name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  ct_set_warnings(${name})
endfunction()

ct_add_fuzzer(fuzz_config ConfigFuzz.cpp LIBS ct::optcon)
ct_add_fuzzer(fuzz_cost_function CostFunctionFuzz.cpp LIBS ct::optcon)
ct_add_fuzzer(fuzz_urdf UrdfFuzz.cpp LIBS ct::rbd)

# ct_add_example(<name>): examples/<name>/main.cpp, run by the test suite as a smoke test that
# writes its CSV output into the build tree and checks its own results (non-zero exit on failure).
function(ct_add_example name)
  cmake_parse_arguments(ARG "" "" "LIBS;PLOT" ${ARGN})
  add_executable(example_${name} ${name}/main.cpp)
  target_link_libraries(example_${name} PRIVATE ct::core ${ARG_LIBS})
  ct_set_warnings(example_${name})
  set_target_properties(example_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${name})
  if(CT_BUILD_TESTS)
    add_test(NAME example_${name} COMMAND example_${name} ${CMAKE_CURRENT_BINARY_DIR}/${name}/out)
    set_tests_properties(example_${name} PROPERTIES LABELS "example;smoke" TIMEOUT 120
                         FIXTURES_SETUP example_${name}_output)
    # PLOT <columns>: the plotting helper turns the example's CSV into a PNG.
    if(ARG_PLOT)
      set(out ${CMAKE_CURRENT_BINARY_DIR}/${name}/out)
      add_test(NAME example_${name}_plot
        COMMAND ${PROJECT_SOURCE_DIR}/scripts/plot ${out}/${name}.csv ${out}/${name}.png
                --title ${name} --columns ${ARG_PLOT})
      set_tests_properties(example_${name}_plot PROPERTIES LABELS "example;smoke"
                           FIXTURES_REQUIRED example_${name}_output)
    endif()
  endif()
endfunction()

ct_add_example(damped_oscillator)
ct_add_example(pid_loop)
ct_add_example(symplectic_pendulum)
ct_add_example(control_simulator)
ct_add_example(lqr_oscillator LIBS ct::optcon PLOT open_position,lqr_position,lqr_force)
ct_add_example(ilqr_pendulum LIBS ct::optcon PLOT angle,rate,torque)
ct_add_example(gnms_quadrotor LIBS ct::optcon PLOT x,y,z)
ct_add_example(dms_oscillator LIBS ct::optcon
               PLOT held_position,held_force,linear_position,linear_force)
ct_add_example(quadrotor_nmpc LIBS ct::optcon ct::models PLOT x,y,z)
ct_add_example(hya_reaching LIBS ct::models PLOT ee_x,ee_y,ee_z,target_x,target_y,target_z)
ct_add_example(hyq_nmpc LIBS ct::models)

if(CT_BUILD_TESTS)
  # The plotting helper turns the oscillator's CSV into a PNG.
  set(out ${CMAKE_CURRENT_BINARY_DIR}/damped_oscillator/out)
  add_test(NAME example_damped_oscillator_plot
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/plot ${out}/damped_oscillator.csv ${out}/damped_oscillator.png
            --title "smoke test")
  set_tests_properties(example_damped_oscillator_plot PROPERTIES LABELS "example;smoke"
                       FIXTURES_REQUIRED example_damped_oscillator_output)
endif()

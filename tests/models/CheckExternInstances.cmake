# cmake -DNM=<nm> -DOBJECT=<object file> -P CheckExternInstances.cmake
# Fails unless every pattern below names a function the object calls (undefined there) and none
# that it defines (a weak or strong definition: a second compile of a library's instance).
set(patterns
  "ct::rbd::rnea<double>"
  "ct::rbd::aba<double>"
  "ct::rbd::crba<double>"
  "ct::rbd::frameJacobian<double>"
  "ct::optcon::GNRiccatiSolver<-1, -1>::solve\\(\\)")
execute_process(COMMAND ${NM} -C ${OBJECT} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${OBJECT}")
endif()
string(REPLACE "\n" ";" lines "${symbols}")
set(failures "")
foreach(pattern ${patterns})
  set(called FALSE)
  foreach(line ${lines})
    if(line MATCHES "${pattern}")
      if(line MATCHES "^ +U ")
        set(called TRUE)
      else()
        list(APPEND failures "compiled again in the user's file: ${line}")
      endif()
    endif()
  endforeach()
  if(NOT called)
    list(APPEND failures "not called from the library: ${pattern}")
  endif()
endforeach()
if(failures)
  string(REPLACE ";" "\n  " text "${failures}")
  message(FATAL_ERROR "Explicit instances not seen by a user's file:\n  ${text}")
endif()
message(STATUS "every probed call goes to the library's instance")

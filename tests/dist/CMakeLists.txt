# Training over MPI ranks (docs/distributed.md): mpirun -np 2 end to end, one ctest per scenario,
# labelled dist. Built without MPI (SKILLBRIDGE_MPI=OFF), each reports SKIP rather than passing.
set(_py /usr/bin/python3)
if(NOT EXISTS ${_py})
  message(STATUS "dist tests: ${_py} not found, not registered")
  return()
endif()
if(SKILLBRIDGE_MPI)
  set(_mpi ON)
else()
  set(_mpi OFF)
endif()
foreach(_scenario identity resume killed-rank bad-input hrl-identity hrl-resume hrl-killed-rank)
  add_test(NAME "dist: ${_scenario}"
           COMMAND ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_train_test.py ${_scenario})
  set_tests_properties("dist: ${_scenario}" PROPERTIES
                       ENVIRONMENT "SKILLBRIDGE_BIN=$<TARGET_FILE:skillbridge>;SKILLBRIDGE_MPI=${_mpi}"
                       SKIP_RETURN_CODE 77 LABELS dist TIMEOUT 1500 RUN_SERIAL TRUE)
endforeach()

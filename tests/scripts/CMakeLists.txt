# The sweep and report tools' tests (scripts/sweep, scripts/report; docs/sweeps.md): pytest under
# Debian's /usr/bin/python3 (tomllib, python3-matplotlib, python3-numpy, python3-pytest), with
# the built binary for the end-to-end sweep and the repository's sweep files.
set(SB_SCRIPTS_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python interpreter of scripts/sweep and scripts/report")
if(NOT EXISTS "${SB_SCRIPTS_PYTHON}")
  message(STATUS "scripts tests: ${SB_SCRIPTS_PYTHON} not found, not registered")
  return()
endif()
add_test(NAME scripts
         COMMAND ${SB_SCRIPTS_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
# SKILLBRIDGE_MPI: test_ranks.py runs one sweep through mpirun when the build has MPI
if(SKILLBRIDGE_MPI)
  set(_scripts_mpi ON)
else()
  set(_scripts_mpi OFF)
endif()
set_tests_properties(scripts PROPERTIES
                     ENVIRONMENT "SKILLBRIDGE_BIN=$<TARGET_FILE:skillbridge>;MPLBACKEND=Agg;SKILLBRIDGE_MPI=${_scripts_mpi}")

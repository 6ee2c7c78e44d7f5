# The Python module `skillbridge` (docs/python.md): a compiled core (_core, pybind11) and the
# Python package around it, laid out in ${CMAKE_BINARY_DIR}/python so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import skillbridge"
# works straight after a build. Built only when Debian's pybind11-dev is installed.
#
# why Debian's interpreter by default: python3 on PATH may be another installation (pyenv)
# whose ABI and numpy differ from the Debian packages the module is built and tested with.
set(SKILLBRIDGE_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python interpreter to build the module for")
if(NOT EXISTS "${SKILLBRIDGE_PYTHON}")
  message(STATUS "python: ${SKILLBRIDGE_PYTHON} not found, Python module not built")
  return()
endif()
set(Python_EXECUTABLE "${SKILLBRIDGE_PYTHON}" CACHE FILEPATH "" FORCE)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "python: pybind11 not found (apt-get install pybind11-dev), Python module not built")
  return()
endif()
message(STATUS "python: building module skillbridge for ${Python_EXECUTABLE} (pybind11 ${pybind11_VERSION})")

# why: the module is a shared object, so the static libraries it links must be
# position-independent; -fno-semantic-interposition keeps calls inside them as direct (and
# inlinable) as in the executable's -fPIE build. Neither changes floating-point results.
foreach(lib sb_common sb_physics sb_env sb_tasks sb_rl sb_hrl sb_render sb_app)
  get_target_property(_type ${lib} TYPE)
  if(NOT _type STREQUAL "INTERFACE_LIBRARY")
    set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
  endif()
endforeach()

set(SB_PY_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/skillbridge)
file(GLOB _py_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
pybind11_add_module(_core ${_py_srcs})
target_link_libraries(_core PRIVATE sb_app sb_tasks sb_hrl sb_rl sb_render)
target_compile_options(_core PRIVATE -fno-semantic-interposition)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SB_PY_PACKAGE_DIR})

# The pure-Python part of the package, copied next to the compiled core (re-copied on change).
file(GLOB _py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/skillbridge/*.py)
foreach(f ${_py_files})
  get_filename_component(_name ${f} NAME)
  configure_file(${f} ${SB_PY_PACKAGE_DIR}/${_name} COPYONLY)
endforeach()

# The Python tests, under ctest like the doctest areas. pytest exits 5 when it collects no test,
# which ctest counts as a failure; conftest.py also fails a session that ran none.
add_test(NAME python
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(python PROPERTIES
                     ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SKILLBRIDGE_BIN=$<TARGET_FILE:skillbridge>;SKILLBRIDGE_ROOT=${SB_SOURCE_ROOT}")

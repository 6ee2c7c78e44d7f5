# One doctest binary per area; each globs tests/<area>/*_test.cc. ctest runs every doctest case as
# its own test, named "<area>: <case>" and labelled <area> (ctest -L physics, ctest -R '^rl: '),
# so a failure names its case and ctest -j spreads the cases over the cores.
add_library(sb_doctest_main STATIC doctest_main.cc)
target_link_libraries(sb_doctest_main PUBLIC doctest::doctest)

function(sb_test_area area)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*_test.cc)
  if(NOT _srcs)
    return()
  endif()
  add_executable(test_${area} ${_srcs})
  target_link_libraries(test_${area} PRIVATE sb_doctest_main ${ARGN})
  target_compile_definitions(test_${area} PRIVATE SB_SOURCE_DIR="${SB_SOURCE_ROOT}")
  target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/
  # why at build time: the case list is read from the built binary, so a new case needs no
  # re-run of cmake (doctest_discover_tests' scheme, with tests/doctest_discover.cmake's parser)
  set(_cases ${CMAKE_CURRENT_BINARY_DIR}/test_${area}_cases.cmake)
  add_custom_command(
    TARGET test_${area} POST_BUILD
    BYPRODUCTS ${_cases}
    COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:test_${area}> -D WORKING_DIR=${CMAKE_BINARY_DIR}
            -D AREA=${area} -D OUT=${_cases} -P ${CMAKE_CURRENT_SOURCE_DIR}/doctest_discover.cmake
    VERBATIM)
  # before the first build: one placeholder test that fails, so a missing list is never silent
  set(_include ${CMAKE_CURRENT_BINARY_DIR}/test_${area}_include.cmake)
  file(WRITE ${_include}
       "if(EXISTS \"${_cases}\")\n  include(\"${_cases}\")\nelse()\n"
       "  add_test(${area}_NOT_BUILT ${area}_NOT_BUILT)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_include})
endfunction()

sb_test_area(physics sb_physics)
sb_test_area(env sb_env)
sb_test_area(tasks sb_tasks)
sb_test_area(rl sb_rl sb_tasks)
sb_test_area(hrl sb_hrl sb_tasks)
sb_test_area(render sb_render)
sb_test_area(integration sb_app sb_tasks sb_render)
sb_test_area(fidelity sb_fidelity)
sb_test_area(dist sb_dist sb_rl)  # ranks as threads (tests/dist/thread_ranks_test.cc)
add_subdirectory(dist)  # mpirun end to end (docs/distributed.md)
add_subdirectory(scripts)  # pytest of scripts/sweep and scripts/report (docs/sweeps.md)

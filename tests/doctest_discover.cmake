# Run at build time (cmake -P), after a test binary links: lists its doctest cases and writes the
# ctest file with one test per case, named "<area>: <case>" and labelled <area>.
# why not doctest's own doctestAddTests.cmake: it splits the listing as a CMake list, so a case
# name with ';' (common here) or an unbalanced '[' becomes two tests that each match nothing and
# pass. Here such characters are masked while splitting, and the parsed count is checked against
# doctest's own.
# Inputs: EXE, WORKING_DIR, AREA, OUT.
execute_process(COMMAND "${EXE}" --list-test-cases OUTPUT_VARIABLE listing RESULT_VARIABLE rc
                WORKING_DIRECTORY "${WORKING_DIR}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${EXE} --list-test-cases failed (${rc}):\n${listing}")
endif()
string(REPLACE ";" "@SB_SEMICOLON@" listing "${listing}")
string(REPLACE "[" "@SB_LBRACKET@" listing "${listing}")
string(REPLACE "]" "@SB_RBRACKET@" listing "${listing}")
string(REPLACE "\n" ";" lines "${listing}")
set(script "")
set(count 0)
set(expected -1)
foreach(line IN LISTS lines)
  if(line MATCHES "^@SB_LBRACKET@doctest@SB_RBRACKET@ unskipped test cases passing the current filters: ([0-9]+)")
    set(expected ${CMAKE_MATCH_1})
    continue()
  endif()
  if(line STREQUAL "" OR line MATCHES "^=+$" OR line MATCHES "^@SB_LBRACKET@doctest@SB_RBRACKET@")
    continue()
  endif()
  string(REPLACE "@SB_SEMICOLON@" ";" name "${line}")
  string(REPLACE "@SB_LBRACKET@" "[" name "${name}")
  string(REPLACE "@SB_RBRACKET@" "]" name "${name}")
  # doctest's filter splits on ',' unless escaped; '*' and '?' only widen it to the name itself
  string(REPLACE "," "\\," filter "${name}")
  string(APPEND script
         "add_test([==[${AREA}: ${name}]==] \"${EXE}\" [==[--test-case=${filter}]==])\n"
         "set_tests_properties([==[${AREA}: ${name}]==] PROPERTIES WORKING_DIRECTORY \"${WORKING_DIR}\""
         " LABELS ${AREA} FAIL_REGULAR_EXPRESSION [==[test cases: +0 \\|]==])\n")
  math(EXPR count "${count} + 1")
endforeach()
if(NOT count EQUAL expected)
  message(FATAL_ERROR "${EXE}: parsed ${count} test cases, doctest lists ${expected}")
endif()
file(WRITE "${OUT}" "${script}")

# hsfanim_add_test(NAME sources...): a doctest executable with the shared
# main and the test-support helpers, registered with ctest per test case.
include(${doctest_DIR}/doctest.cmake)

function(hsfanim_add_test name)
  add_executable(${name} ${ARGN}
    ${PROJECT_SOURCE_DIR}/tests/support/test_main.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/lint_string.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(${name} PRIVATE doctest::doctest)
  hsfanim_warnings(${name})
  # A hang guard, not a measurement: the slowest case takes seconds under
  # ASan; a cost that grows with the square of a test's program would not.
  doctest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES TIMEOUT 300)
endfunction()

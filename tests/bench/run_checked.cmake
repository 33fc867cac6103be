# include(run_checked.cmake): run(COMMAND...) runs a command of a -P script
# and stops the script, printing its output, unless it exits 0; its stdout and
# stderr are then in ${out}. Shared by the bench scripts' tests.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}\nexit status ${rc}\n${out}${err}")
  endif()
  set(out "${out}${err}" PARENT_SCOPE)
endfunction()

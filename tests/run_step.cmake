# For the installed-package tests: runs one command and fails the test,
# naming it, when the command fails.
#   polyblend_run_step(<command> <argument>...)
function(polyblend_run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "step failed (${result}): ${ARGN}")
  endif()
endfunction()

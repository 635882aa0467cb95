# Runs Doxygen on the configured DOXYFILE with its output in OUTPUT and
# reports the warnings; with FAIL_ON_WARNINGS set, any warning is an error.
#   cmake -DDOXYGEN=... -DDOXYFILE=... -DOUTPUT=... [-DFAIL_ON_WARNINGS=ON] -P run_doxygen.cmake
file(MAKE_DIRECTORY "${OUTPUT}")
set(log "${OUTPUT}/warnings.log")
# A wrapper, so that the test and the doc target can write to different places.
file(WRITE "${OUTPUT}/Doxyfile.run"
  "@INCLUDE = \"${DOXYFILE}\"\nOUTPUT_DIRECTORY = \"${OUTPUT}\"\nWARN_LOGFILE = \"${log}\"\n")
execute_process(COMMAND "${DOXYGEN}" "${OUTPUT}/Doxyfile.run" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "doxygen failed with status ${status}")
endif()
file(READ "${log}" warnings)
if(warnings STREQUAL "")
  message(STATUS "The manual: ${OUTPUT}/html/index.html")
elseif(FAIL_ON_WARNINGS)
  message(FATAL_ERROR "Doxygen warnings:\n${warnings}")
else()
  message(WARNING "Doxygen warnings:\n${warnings}")
endif()

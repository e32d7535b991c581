# Runs PROGRAM CASE and passes when it exits non-zero and its output holds REPORT.
execute_process(COMMAND ${PROGRAM} ${CASE} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} ${CASE} exited 0: the sanitizer did not stop it\n${out}${err}")
endif()
string(FIND "${out}${err}" "${REPORT}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${PROGRAM} ${CASE} failed (${rc}) without the report '${REPORT}':\n${out}${err}")
endif()

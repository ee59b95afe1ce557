# A bad flag must give one error line on stderr and exit code 2.
execute_process(COMMAND ${BIN} run --scene arm_home --seconds abc
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit code 2, got ${rc}: ${err}")
endif()
string(STRIP "${err}" err)
if(err MATCHES "\n" OR NOT err MATCHES "--seconds")
  message(FATAL_ERROR "expected one line naming --seconds, got: ${err}")
endif()

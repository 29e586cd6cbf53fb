# SPDX-License-Identifier: MIT
# cmake -DCMD="prog|arg|..." -DEXPECT_RC=N [-DEXPECT_STDOUT=regex] [-DEXPECT_STDERR=regex] -P RunExpect.cmake
# Runs a command and fails unless its exit code and output match exactly what is expected.
string(REPLACE "|" ";" CMD "${CMD}")
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 120)
set(fail "")
if(NOT "${rc}" STREQUAL "${EXPECT_RC}")
  string(APPEND fail "exit code ${rc}, expected ${EXPECT_RC}\n")
endif()
if(DEFINED EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  string(APPEND fail "stdout does not match '${EXPECT_STDOUT}'\n")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  string(APPEND fail "stderr does not match '${EXPECT_STDERR}'\n")
endif()
if(fail)
  message(FATAL_ERROR "${CMD}\n${fail}--- stdout:\n${out}\n--- stderr:\n${err}")
endif()

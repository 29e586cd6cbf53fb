# SPDX-License-Identifier: MIT
# cmake -DCLANG_FORMAT=... -DSOURCE_DIR=... -P FormatCheck.cmake
# Fails when any C/C++ file in the project differs from what clang-format would write.
file(GLOB_RECURSE files RELATIVE ${SOURCE_DIR}
     ${SOURCE_DIR}/include/*.hpp ${SOURCE_DIR}/include/*.h ${SOURCE_DIR}/apps/*.cpp
     ${SOURCE_DIR}/apps/*.hpp ${SOURCE_DIR}/tests/*.cpp ${SOURCE_DIR}/tests/*.hpp
     ${SOURCE_DIR}/tests/*.c ${SOURCE_DIR}/bench/*.cpp ${SOURCE_DIR}/bench/*.hpp
     ${SOURCE_DIR}/capi/*.cpp ${SOURCE_DIR}/capi/*.h ${SOURCE_DIR}/tests/*.h)
list(FILTER files EXCLUDE REGEX "^build")
set(bad "")
foreach(f ${files})
  execute_process(COMMAND ${CLANG_FORMAT} --style=file --dry-run --Werror ${f}
                  WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    list(APPEND bad ${f})
  endif()
endforeach()
if(bad)
  string(REPLACE ";" "\n  " bad_list "${bad}")
  message(FATAL_ERROR "Not clang-formatted (run scripts/format.sh):\n  ${bad_list}")
endif()
list(LENGTH files n)
message(STATUS "format_check: ${n} files clean")

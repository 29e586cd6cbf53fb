# SPDX-License-Identifier: MIT
# Shared by the cmake -P output checks (SimOutputs.cmake, PendulumOutputs.cmake), after they
# define fail(<message parts...>).

# expect_files(<dir> <names...>): exactly these files (hidden ones and *.partial included).
function(expect_files dir)
  file(GLOB found RELATIVE ${dir} ${dir}/* ${dir}/.*)
  list(SORT found)
  set(want ${ARGN})
  list(SORT want)
  if(NOT "${found}" STREQUAL "${want}")
    fail("${dir} holds [${found}], expected [${want}]")
  endif()
endfunction()

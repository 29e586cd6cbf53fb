# SPDX-License-Identifier: MIT
# cmake -DAUG_SIM=<aug_sim> -DDOC=<docs/aug_sim.md> -P TraceColumnsDoc.cmake
# The table of trace columns in the docs is the code's: the block between
# <!-- trace-columns:begin --> and <!-- trace-columns:end --> must equal `aug_sim --list-columns`
# (sim::Columns<TraceRow>::list). scripts/results.sh rewrites the block from it.

execute_process(COMMAND ${AUG_SIM} --list-columns RESULT_VARIABLE rc OUTPUT_VARIABLE code
                ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${AUG_SIM} --list-columns: exit ${rc}\n${err}")
endif()

file(READ ${DOC} doc)
set(begin "<!-- trace-columns:begin -->")
set(end "<!-- trace-columns:end -->")
string(FIND "${doc}" "${begin}" a)
string(FIND "${doc}" "${end}" b)
if(a EQUAL -1 OR b EQUAL -1 OR b LESS a)
  message(FATAL_ERROR "${DOC}: no '${begin}' ... '${end}' block (the trace column table)")
endif()
string(LENGTH "${begin}" n)
math(EXPR a "${a} + ${n}")
math(EXPR len "${b} - ${a}")
string(SUBSTRING "${doc}" ${a} ${len} block)

string(STRIP "${code}" code)
string(STRIP "${block}" block)
if(NOT block STREQUAL code)
  message(FATAL_ERROR
          "${DOC}: the trace-columns table differs from `aug_sim --list-columns` (the columns "
          "declared in include/aug/record/trace.hpp, Columns<TraceRow>::list).\n"
          "Fix: run `bash scripts/results.sh` (it rewrites the block from "
          "./build/apps/aug_sim --list-columns); edit names, units and meanings in trace.hpp, "
          "not in the docs.\n"
          "--- the code's table:\n${code}\n--- the docs' table:\n${block}\n")
endif()

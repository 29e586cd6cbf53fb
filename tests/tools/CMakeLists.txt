# SPDX-License-Identifier: MIT
# The figure tool (tools/plot_traces.py) is Python: run its unittest suite with the interpreter
# CMake found (tests/CMakeLists.txt; python3-matplotlib comes from scripts/install-deps.sh --plots,
# which scripts/test.sh runs).
aug_add_python_test(tools_plot_traces ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_traces.py)
set_tests_properties(tools_plot_traces PROPERTIES TIMEOUT 300 LABELS tools)
# tools/plot_mission.py (the mission figures), the same way.
aug_add_python_test(tools_plot_mission ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_mission.py)
set_tests_properties(tools_plot_mission PROPERTIES TIMEOUT 300 LABELS tools)

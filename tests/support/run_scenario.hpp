// SPDX-License-Identifier: MIT
#pragma once
// One recorder type for the tests that fly whole scenarios: aug::sim::run is a template on its
// recorder, so every lambda passed to it compiles the whole simulation again (both structures,
// both integrators, the EKF, missions); through run_scenario it is compiled once per executable
// (run_scenario.cpp), which is most of the sanitizer build's time otherwise. A std::function call
// per trace row costs nothing a test notices.
#include <functional>
#include <string>

#include "aug/sim/run.hpp"

namespace aug::test {

sim::RunOutcome run_scenario(const sim::Scenario& sc, const std::string& name,
                             const std::function<void(const sim::TraceRow&)>& record);

}  // namespace aug::test

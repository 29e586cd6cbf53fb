// SPDX-License-Identifier: MIT
#pragma once
// The whole simulation, compiled once: aug::sim::run is a template on its recorder, so every
// lambda passed to it compiles both structures, both integrators, the EKF and the missions
// again. The apps (aug_sim, aug_mc, aug_tune) and the scenario tests call run_scenario, built
// once per build directory (library aug_scenario_run), which is most of a build's time
// otherwise. A std::function call per trace row costs nothing next to the plant's step.
// This header names the types only: aug/scenario/run.hpp (about 15 s of compiling, for the
// controllers' designs it instantiates) is included by run_scenario.cpp alone.
#include <functional>
#include <string>

#include "aug/record/trace.hpp"
#include "aug/scenario/run_outcome.hpp"
#include "aug/scenario/scenario.hpp"

namespace aug::apps {

using Recorder = std::function<void(const sim::TraceRow&)>;

/// sim::run(sc, name, record): flies controller `name` of `sc`; a refusal of sim::run is thrown
/// as std::invalid_argument with its message (the apps' boundary).
sim::RunOutcome run_scenario(const sim::Scenario& sc, const std::string& name,
                             const Recorder& record);

}  // namespace aug::apps

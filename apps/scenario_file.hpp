// SPDX-License-Identifier: MIT
#pragma once
// Reading a scenario from a TOML file (format: docs/scenarios.md). Every key is checked:
// a malformed file, an unknown key, or a value of the wrong type or range throws ScenarioError
// with the file, the key (and its line) and the problem. One reader per section in scenario/,
// their keys in scenario/keys.hpp; the TOML helper they share is toml_section.hpp. The reader is
// compiled once (scenario_file.cpp, library aug_scenario_reader): its sections' code is about
// 6 s of compiling (9 s under the sanitizers) in every translation unit that would include it.

#include <filesystem>

#include "aug/scenario/scenario.hpp"
#include "toml_section.hpp"

namespace aug::apps {

/// Reads and checks a scenario file. The scenario's name is the file's stem. Throws
/// ScenarioError naming the file, the key (and its line) and the problem.
sim::Scenario read_scenario_file(const std::filesystem::path& path);

}  // namespace aug::apps

// SPDX-License-Identifier: MIT
#pragma once
// A shipped scenario file with one piece of text replaced, read as aug_sim reads it: what the
// reader says about the edit.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../../apps/scenario_file.hpp"
#include "../support/scratch.hpp"

namespace aug::test {

/// The reader's error for `file` with the first `from` replaced by `to` ("" when it reads).
inline std::string error_with(const std::filesystem::path& file, const std::string& from,
                              const std::string& to) {
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  const std::filesystem::path p = scratch_path("edited") / file.filename();
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
  try {
    (void)apps::read_scenario_file(p);
  } catch (const apps::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace aug::test

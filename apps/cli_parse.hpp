// SPDX-License-Identifier: MIT
#pragma once
// Command-line parsing shared by the apps: CLI11 with the project's exit codes
// (0 for --help/--version, 2 for any usage error, message and usage hint on stderr).
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <ostream>

namespace aug::apps {

constexpr int kExitUsage = 2;

/// Parses argv; returns an exit code when the program must stop now, nothing to go on. The help,
/// version and error texts go to `out` / `err` (the fuzzer passes streams that discard them).
inline std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv,
                                             std::ostream& out = std::cout,
                                             std::ostream& err = std::cerr) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e, out, err);
    return rc == 0 ? 0 : kExitUsage;
  }
  return std::nullopt;
}

}  // namespace aug::apps

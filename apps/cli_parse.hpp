#pragma once
// Command-line parsing shared by the apps: CLI11 with the project's exit codes
// (0 for --help/--version, 2 for any usage error, message and usage hint on stderr).
#include <CLI/CLI.hpp>
#include <optional>

namespace aug::apps {

constexpr int kExitUsage = 2;

/// Parses argv; returns an exit code when the program must stop now, nothing to go on.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitUsage;
  }
  return std::nullopt;
}

}  // namespace aug::apps

// SPDX-License-Identifier: MIT
#pragma once
// Scratch files of a test process: every path is inside one folder of this process,
// <tmp>/aug_test.<pid>/ (ctest runs test cases in parallel processes), which is removed with
// everything in it when the process exits, so no test leaves files in /tmp behind.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace aug::test {

/// This process's scratch folder (created on first use, removed at exit).
inline const std::filesystem::path& scratch_dir() {
  struct Dir {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("aug_test." + std::to_string(::getpid()));
    Dir() { std::filesystem::create_directories(path); }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

/// `name` inside this process's scratch folder.
inline std::filesystem::path scratch_path(const std::string& name) {
  return scratch_dir() / name;
}

}  // namespace aug::test

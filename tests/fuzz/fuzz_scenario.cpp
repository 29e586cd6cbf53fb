// SPDX-License-Identifier: MIT
// libFuzzer harness for the scenario reader: any input must either read or be refused
// with a ScenarioError; a crash, a sanitizer report, another exception, a leak or a hang is a bug.
// Built by tests/fuzz/Fuzz.cmake with clang -fsanitize=fuzzer,address,undefined and run by
// RunFuzz.cmake (ctest labels `fuzz` and `explore`); the shipped scenarios and the fixtures are
// the seed corpus.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "../../apps/scenario_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // One file in the working directory (RunFuzz.cmake gives each harness its own), removed after
  // each input (libFuzzer's exit skips static destructors). A fixed name, not the pid: the
  // reader's messages carry the path, and what they compare steers libFuzzer's mutations, so a
  // seeded run is the same run every time.
  static const std::string path = "aug_fuzz_scenario.toml";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  struct Remove {
    ~Remove() { ::unlink(path.c_str()); }
  } remove;
  try {
    (void)aug::apps::read_scenario_file(path);
  } catch (const aug::apps::ScenarioError&) {
    // refused with a message: fine
  }
  return 0;
}

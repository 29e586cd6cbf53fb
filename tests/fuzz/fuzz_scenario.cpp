// libFuzzer harness for the scenario reader (issue 16): any input must either read or be refused
// with a ScenarioError; a crash, a sanitizer report, another exception, a leak or a hang is a bug.
// Built and run by tests/fuzz/RunFuzz.cmake (ctest label `fuzz`) with clang -fsanitize=fuzzer,
// address,undefined; the shipped scenarios and the fixtures are the seed corpus.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "../../apps/scenario_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // One file per process, removed after each input (libFuzzer's exit skips static destructors).
  static const std::string path = "/tmp/aug_fuzz_scenario." + std::to_string(::getpid()) + ".toml";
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

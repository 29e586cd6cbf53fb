// SPDX-License-Identifier: MIT
// libFuzzer harness for aug_sim's command line: the input is split into argv words
// (at NUL bytes when it has any, else at whitespace) and parsed by the very CLI11 definition
// aug_sim uses (apps/aug_sim_cli.hpp), then checked as aug_sim checks it before running: the
// option values, and the overrides applied to a shipped scenario read once at start-up
// (prepare_run: loop options, outer rate, mode / integrator, structure, controller, trace size).
// Any input must parse and pass, or be refused with an exit code or std::invalid_argument; a
// crash, a sanitizer report, another exception, an option value outside its documented range or
// a hang is a bug. Nothing per input touches the disk or runs a simulation. Built by
// tests/fuzz/Fuzz.cmake, run by RunFuzz.cmake, seeded with tests/fuzz/cli_seeds/.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include "../../apps/aug_sim_cli.hpp"
#include "../../apps/scenario_file.hpp"

namespace {

struct NullBuf : std::streambuf {
  int_type overflow(int_type c) override { return traits_type::not_eof(c); }
};

std::vector<std::string> words_of(const std::uint8_t* data, std::size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  const bool nul = in.find('\0') != std::string::npos;
  std::vector<std::string> words;
  std::string w;
  bool open = false;
  for (char c : in) {
    const bool sep = nul ? c == '\0' : (c == ' ' || c == '\t' || c == '\n' || c == '\r');
    if (!sep) {
      w += c;
      open = true;
    } else if (open || nul) {
      words.push_back(w);
      w.clear();
      open = false;
    }
  }
  if (open) words.push_back(w);
  return words;
}

[[noreturn]] void bug(const char* what) {
  std::fprintf(stderr, "fuzz_cli: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const aug::sim::Scenario nominal =
      aug::apps::read_scenario_file(AUG_FUZZ_SCENARIO);  // once: the disk is not fuzzed here
  const std::vector<std::string> words = words_of(data, size);
  std::vector<const char*> argv{"aug_sim"};
  for (const auto& w : words)
    argv.push_back(w.c_str());
  argv.push_back(nullptr);

  NullBuf null_buf;
  std::ostream sink(&null_buf);
  aug::apps::SimOptions o;
  const auto app = aug::apps::make_sim_cli(o);
  if (aug::apps::parse_command_line(*app, int(argv.size() - 1), argv.data(), sink, sink)) return 0;
  try {
    aug::apps::check_sim_options(*app, o);
  } catch (const std::invalid_argument&) {
    return 0;  // refused with a message: fine
  }
  // What the parser promises aug_sim's main() (it dereferences the names' parse unchecked).
  if (o.jobs < 1 || o.jobs > 256) bug("--jobs outside 1..256 accepted");
  if (o.thin && (*o.thin < 1 || *o.thin > 1000000)) bug("--thin outside 1..1e6 accepted");
  namespace sim = aug::sim;
  if (!o.mode.empty() && !sim::parse_name<sim::Mode>(o.mode)) bug("bad --mode accepted");
  if (!o.integrator.empty() && !sim::parse_name<sim::Integrator>(o.integrator))
    bug("bad --integrator accepted");
  if (!o.structure.empty() && !sim::parse_name<sim::Structure>(o.structure))
    bug("bad --structure accepted");
  for (const auto& s : o.scenarios)
    if (s.empty()) bug("empty --scenario accepted");
  try {
    sim::Scenario sc = nominal;
    aug::apps::prepare_run(sc, AUG_FUZZ_SCENARIO, o, sink);
    if (!(sc.loop.duration > 0 && sc.loop.sample_time > 0)) bug("a non-positive time accepted");
  } catch (const std::invalid_argument&) {
    // refused with a message: fine
  }
  return 0;
}

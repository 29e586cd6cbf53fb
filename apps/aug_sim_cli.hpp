// SPDX-License-Identifier: MIT
#pragma once
// aug_sim's command line: the options (SimOptions), their CLI11 definition and the checks of
// their values that need neither the disk nor a simulation. aug_sim's main() and the CLI fuzzer
// (tests/fuzz/fuzz_cli.cpp) both use it, so the fuzzer parses exactly what aug_sim parses.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "aug/core/error_message.hpp"
#include "aug/scenario/names.hpp"
#include "aug/scenario/scenario.hpp"
#include "aug/version.hpp"
#include "cli_parse.hpp"
#include "csv_writer.hpp"
#include "run_checks.hpp"

namespace aug::apps {

/// Everything aug_sim's command line sets.
struct SimOptions {
  std::vector<std::string> scenarios;
  std::string controller = "all", mode, integrator, structure, pitch_reference, out_dir = "out";
  std::optional<double> sample_time, outer_sample_time, duration;
  std::optional<int> thin;  // absent: each file's `thin` (1 unless the file says)
  int jobs = 1;
  bool list = false, list_columns = false, continue_past = false;
};

namespace sim_cli_detail {
/// CLI11 validator accepting exactly the names of E (aug/scenario/names.hpp).
template <class E>
CLI::IsMember names_of() {
  std::vector<std::string> names;
  for (const auto& entry : sim::EnumNames<E>::list)
    names.emplace_back(entry.second);
  return CLI::IsMember(names);
}
}  // namespace sim_cli_detail

/// A command-line value as a message shows it: in quotes, control characters escaped (\n, \xHH:
/// a name with a newline does not break the message's line), and cut after 200 characters with
/// the full length (a 100 kB argument is not echoed whole).
inline std::string shown(const std::string& v) {
  std::string out = "'";
  std::size_t n = 0;
  for (const char c : v) {
    if (++n > 200) break;
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      const char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  out += "'";
  if (v.size() > 200) out += "... (" + std::to_string(v.size()) + " characters)";
  return out;
}

/// aug_sim's CLI11 application, its options bound to `o` (which must outlive it).
inline std::unique_ptr<CLI::App> make_sim_cli(SimOptions& o) {
  using sim_cli_detail::names_of;
  auto app = std::make_unique<CLI::App>(
      "Closed-loop simulation of the glider's sliding-mode pitch and buoyancy control.\n"
      "Writes DIR/<scenario>_<controller>.csv (one row per 0.1 s of simulated time unless the file "
      "or --thin says) and DIR/metrics.csv\n"
      "(and DIR/yos.csv for missions: one row per yo).\n"
      "Exit 0 when every run completes, 1 when a run fails or leaves the envelope, 2 on usage\n"
      "errors (bad option, unknown scenario, malformed scenario file, unwritable DIR).");
  app->add_option("--scenario", o.scenarios,
                  "scenario NAME (looked up in $AUG_SCENARIO_PATH, then the source tree's and the "
                  "installed data/scenarios) or PATH to a .toml file; repeat "
                  "for several, or 'all' for every shipped scenario");
  app->add_option("--controller", o.controller,
                  "controller of the scenario file to run: stw, vgstw (or another name the file "
                  "defines), or all")
      ->capture_default_str();
  app->add_option(
         "--structure", o.structure,
         "cascade (pitch loop commands the mass position; [cascade.*] gains) or paper "
         "(the paper's single-loop law, sign corrected; [controllers.*] gains); default: the "
         "file's 'structure', cascade when absent")
      ->check(names_of<sim::Structure>());
  app->add_option("--mode", o.mode,
                  "sampled (zero-order hold, default of the shipped files) or continuous")
      ->check(names_of<sim::Mode>());
  app->add_option("--integrator", o.integrator,
                  "plant integrator: rk4 or cvode (default: the file's)")
      ->check(names_of<sim::Integrator>());
  app->add_option("--pitch-reference", o.pitch_reference,
                  "shaped (theta_d ramps smoothly to the reference trim's pitch; the [reference] "
                  "shaping keys) or step (the paper's step at t = 0); default: the file's "
                  "'shaping', shaped when absent")
      ->check(CLI::IsMember({"shaped", "step"}));
  app->add_option("--sample-time", o.sample_time,
                  "control sample time Ts [s] (default: the file's)");
  app->add_option(
      "--outer-sample-time", o.outer_sample_time,
      "the cascade's outer (pitch and buoyancy) sample time [s], a whole multiple of "
      "Ts; the mass loop runs at Ts; sets every cascade's, also one with its own [cascade.<name>] "
      "outer_sample_time (default: the file's)");
  app->add_option("--duration", o.duration, "simulated time [s] (default: the file's)");
  app->add_option("--out", o.out_dir, "output folder DIR")->capture_default_str();
  const unsigned cores = std::thread::hardware_concurrency();
  o.jobs = cores > 0 ? int(cores) : 1;
  app->add_option("--jobs", o.jobs,
                  "runs (scenario, controller pairs) in parallel threads; the files are the same "
                  "for any N (default: the number of cores)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  app->add_option("--thin", o.thin,
                  "write every N-th row of the traces (1: every sample; the metrics always use "
                  "every sample); default: the scenario file's `thin`, else one row per 0.1 s "
                  "of simulated time")
      ->check(CLI::Range(1, 1000000));
  app->add_flag("--continue-past-envelope", o.continue_past,
                "keep integrating after the first envelope exit until the state is no longer "
                "finite (the first exit is still reported)");
  app->add_flag("--list", o.list, "list the scenarios found and exit");
  app->add_flag("--list-columns", o.list_columns,
                "print the trace columns (name, unit, meaning) as a Markdown table and exit");
  app->set_version_flag("--version", AUG_VERSION_STRING);
  return app;
}

/// Checks of the parsed values that touch neither the disk nor a simulation; throws
/// std::invalid_argument naming the option and the value as given (exit 2). The scenario files'
/// own checks (LoopOptions::validate, the trace size) follow once the files are read.
inline void check_sim_options(const CLI::App& app, const SimOptions& o) {
  const auto positive = [&](const char* option, const std::optional<double>& v) {
    if (!v || (std::isfinite(*v) && *v > 0)) return;
    const auto& given = app.get_option(option)->results();
    throw std::invalid_argument(std::string(option) + " " + (given.empty() ? "?" : given.back()) +
                                ": must be a finite number > 0 [s]");
  };
  positive("--sample-time", o.sample_time);
  positive("--outer-sample-time", o.outer_sample_time);
  positive("--duration", o.duration);
  if (o.out_dir.empty()) throw std::invalid_argument("--out: the output folder name is empty");
  for (const std::string& s : o.scenarios)
    if (s.empty()) throw std::invalid_argument("--scenario: the scenario name is empty");
}

/// Applies the command line's overrides to the scenario read from `file` and checks the run as
/// aug_sim does before the first simulation (no disk, no simulation): the loop options, the
/// outer rate, the mode / integrator pair, the structure and controller, the trace size. Throws
/// std::invalid_argument (exit 2); warnings (events after the end) go to `warn`.
inline void prepare_run(sim::Scenario& sc, const std::filesystem::path& file, const SimOptions& o,
                        std::ostream& warn) {
  if (!o.mode.empty()) sc.loop.mode = *sim::parse_name<sim::Mode>(o.mode);
  if (!o.integrator.empty()) sc.integrator = *sim::parse_name<sim::Integrator>(o.integrator);
  if (!o.pitch_reference.empty()) sc.shape_pitch = o.pitch_reference == "shaped";
  if (o.sample_time) sc.loop.sample_time = *o.sample_time;
  if (o.outer_sample_time) {  // every cascade's: the option is the one rate of the run
    sc.outer_sample_time = *o.outer_sample_time;
    for (auto& c : sc.cascades)
      c.outer_sample_time = 0;
  }
  if (o.duration) sc.loop.duration = *o.duration;
  sc.loop.continue_past_envelope = o.continue_past;
  if (const Status st = sc.loop.validate(); !st)
    throw std::invalid_argument(file.string() + ": " + to_message(st.error()));
  if (const Result<int> n = sim::outer_decimation(sc); !n) {
    using run_checks_detail::g;
    throw std::invalid_argument(
        file.string() + ": outer sample time " + g(n.error().value, 17) + " s (" +
        (o.outer_sample_time ? "--outer-sample-time" : "key 'outer_sample_time'") +
        ") must be a whole multiple >= 1 of the sample time " + g(sc.loop.sample_time, 17) +
        " s (" + (o.sample_time ? "--sample-time" : "key 'sample_time'") + ")");
  }
  for (const auto& c : sc.cascades)
    if (c.outer_sample_time > 0 && !sim::outer_decimation(sc, &c)) {
      using run_checks_detail::g;
      throw std::invalid_argument(
          file.string() + ": outer sample time " + g(c.outer_sample_time, 17) +
          " s (key 'cascade." + c.name +
          ".outer_sample_time') must be a whole multiple >= 1 of the sample time " +
          g(sc.loop.sample_time, 17) + " s (" +
          (o.sample_time ? "--sample-time" : "key 'sample_time'") + ")");
    }
  if (sc.loop.mode == sim::Mode::continuous && sc.integrator == sim::Integrator::cvode)
    throw std::invalid_argument(
        mode_integrator_conflict(file, !o.mode.empty(), !o.integrator.empty()));
  if (!o.structure.empty()) sc.structure = *sim::parse_name<sim::Structure>(o.structure);
  const std::string structure_name(sim::name_of(sc.structure));
  if (sc.structure == sim::Structure::cascade && sc.cascades.empty())
    throw std::invalid_argument("scenario '" + sc.name + "' has no [cascade.*] controllers");
  if (sc.structure == sim::Structure::paper && sc.single_loops.empty())
    throw std::invalid_argument("scenario '" + sc.name +
                                "' has no [controllers.*] controllers (structure paper)");
  if (o.controller != "all") {
    const auto other = [&](const auto& c) { return c.name != o.controller; };
    auto& cs = sc.single_loops;
    auto& cc = sc.cascades;
    cs.erase(std::remove_if(cs.begin(), cs.end(), other), cs.end());
    cc.erase(std::remove_if(cc.begin(), cc.end(), other), cc.end());
    if (sc.structure == sim::Structure::paper ? cs.empty() : cc.empty())
      throw std::invalid_argument("scenario '" + sc.name + "' has no controller " +
                                  shown(o.controller) + " for structure " + structure_name);
  }
  // Each trace's temporary (csv_writer.hpp) must fit a file name (255 bytes), or the run would
  // fail only when its turn to write comes. The pid is counted at its widest (7 digits: Linux's
  // pid_max is at most 2^22), so the answer does not depend on which process asks.
  const std::size_t suffix = std::string(".0000000@" + temporary_host() + ".XXXXXX.partial").size();
  for (const std::string& ctrl : sc.controller_names()) {
    const std::string trace = sc.name + "_" + ctrl + ".csv";
    if (trace.size() + suffix > 255)
      throw std::invalid_argument(file.string() + ": the trace name " + shown(trace) +
                                  " is too long: its " + std::to_string(trace.size()) +
                                  " characters and its temporary's suffix of " +
                                  std::to_string(suffix) +
                                  " exceed the 255 of a file name; use a shorter file or "
                                  "controller name");
  }
  check_trace_size(file, sc, sim::recording_thin(sc.loop.sample_time, o.thin.value_or(sc.thin)));
  warn_late_events(file, sc, warn);
}

}  // namespace aug::apps

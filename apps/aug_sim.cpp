// aug_sim: closed-loop simulation of the glider scenarios, writing one CSV trace per
// (scenario, controller) and a metrics table. See docs/aug_sim.md.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "aug/sim/names.hpp"
#include "aug/sim/run.hpp"
#include "aug/version.hpp"
#include "cli_parse.hpp"
#include "csv_writer.hpp"
#include "run_checks.hpp"
#include "scenario_file.hpp"
#include "signal_cleanup.hpp"

namespace fs = std::filesystem;
using namespace aug;

namespace {

constexpr int kExitRunFailed = 1;

/// Folders searched for a scenario NAME, in order.
std::vector<fs::path> scenario_dirs(const char* argv0) {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("AUG_SCENARIO_PATH")) dirs.emplace_back(env);
  dirs.emplace_back(AUG_SOURCE_SCENARIO_DIR);
  std::error_code ec;
  const fs::path exe = fs::canonical(fs::path(argv0), ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "aug" / "scenarios");
  dirs.emplace_back(AUG_INSTALL_SCENARIO_DIR);
  return dirs;
}

std::optional<fs::path> find_scenario(const std::string& arg, const std::vector<fs::path>& dirs) {
  const bool is_path = arg.find('/') != std::string::npos ||
                       (arg.size() > 5 && arg.compare(arg.size() - 5, 5, ".toml") == 0);
  if (is_path) return fs::exists(arg) ? std::optional<fs::path>(arg) : std::nullopt;
  for (const auto& d : dirs) {
    const fs::path p = d / (arg + ".toml");
    if (fs::exists(p)) return p;
  }
  return std::nullopt;
}

std::map<std::string, fs::path> list_scenarios(const std::vector<fs::path>& dirs) {
  std::map<std::string, fs::path> found;
  for (const auto& d : dirs) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(d, ec)) {
      if (e.path().extension() == ".toml") found.emplace(e.path().stem().string(), e.path());
    }
  }
  return found;
}

struct RunRecord {
  std::string scenario, structure, controller, integrator, mode;
  sim::RunResult result;
  sim::Metrics metrics;
  bool reference_clipped = false;
  bool mission = false, mission_complete = false;
  std::vector<sim::YoStats> yos;
};

/// CLI11 validator accepting exactly the names of E (aug/sim/names.hpp).
template <class E>
CLI::IsMember names_of() {
  std::vector<std::string> names;
  for (const auto& entry : sim::EnumNames<E>::list)
    names.emplace_back(entry.second);
  return CLI::IsMember(names);
}

std::string status_text(const sim::RunResult& r) {
  return r.status == sim::RunStatus::ok ? "ok" : r.reason;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s)
    q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string metrics_csv(const std::vector<RunRecord>& runs) {
  std::string out =
      "scenario,structure,controller,integrator,mode,status,reference,t_end,first_exit_time";
  for (const auto& c : sim::Columns<sim::Metrics>::list)
    out += std::string(",") + c.name;
  out += '\n';
  for (const auto& r : runs) {
    out += csv_field(r.scenario) + "," + r.structure + "," + r.controller + "," + r.integrator +
           "," + r.mode + "," + csv_field(status_text(r.result)) + "," +
           (r.reference_clipped ? "clipped" : "given");
    for (double v : {r.result.t_end, r.result.first_exit_time}) {
      out += ',';
      apps::append_number(out, v);
    }
    for (const auto& c : sim::Columns<sim::Metrics>::list) {
      out += ',';
      apps::append_number(out, r.metrics.*c.value);
    }
    out += '\n';
  }
  return out;
}

/// yos.csv: one row per yo and (scenario, controller) of the mission runs (docs/metrics.md).
std::string yos_csv(const std::vector<RunRecord>& runs) {
  std::string out = "scenario,controller,integrator";
  for (const auto& c : sim::Columns<sim::YoStats>::list)
    out += std::string(",") + c.name;
  out += '\n';
  for (const auto& r : runs) {
    for (const auto& y : r.yos) {
      out += csv_field(r.scenario) + "," + r.controller + "," + r.integrator;
      for (const auto& c : sim::Columns<sim::YoStats>::list) {
        out += ',';
        apps::append_number(out, c.get(y));
      }
      out += '\n';
    }
  }
  return out;
}

void print_table(const std::vector<RunRecord>& runs) {
  std::printf("%-20s %-7s %-6s %-5s %8s %9s %10s %9s %10s %10s %10s %10s  %s\n", "scenario",
              "struct", "ctrl", "integ", "t_end[s]", "th_ts[s]", "th_sse[deg]", "mem_ts[s]",
              "mem_sse[kg]", "s1_band", "s2_band", "TV(w1)", "status");
  const double deg = 180.0 / 3.14159265358979323846;
  for (const auto& r : runs) {
    const sim::Metrics& m = r.metrics;
    std::printf("%-20s %-7s %-6s %-5s %8.3f %9.3f %10.4g %9.3f %10.3g %10.3g %10.3g %10.4g  %s\n",
                r.scenario.c_str(), r.structure.c_str(), r.controller.c_str(), r.integrator.c_str(),
                r.result.t_end, m.theta_settling_time, m.theta_sse * deg, m.m_em_settling_time,
                m.m_em_sse, m.s1_band, m.s2_band, m.w1_total_variation,
                status_text(r.result).c_str());
  }
}

/// One (scenario, controller) run, its trace streamed to its file.
RunRecord run_one(const sim::Scenario& sc, const std::string& name, const fs::path& out_dir,
                  int thin) {  // thin: --thin, or the file's `thin`
  apps::AtomicFile file(out_dir / (sc.name + "_" + name + ".csv"));
  apps::CsvTraceWriter<sim::TraceRow> trace(file.stream(), thin);
  RunRecord rec;
  rec.scenario = sc.name;
  rec.structure = sim::name_of(sc.structure);
  rec.controller = name;
  rec.integrator = sim::name_of(sc.integrator);
  rec.mode = sim::name_of(sc.loop.mode);
  rec.reference_clipped = sc.reference_clipped;
  const sim::RunOutcome out = sim::run(sc, name, [&](const sim::TraceRow& r) { trace.add(r); });
  rec.result = out.result;
  rec.metrics = out.metrics;
  rec.mission = sc.mission.active;
  rec.mission_complete = out.mission_complete;
  rec.yos = out.yos;
  trace.finish();
  file.commit();
  return rec;
}

/// Every (scenario, controller) pair on `jobs` threads. The records keep the pairs' order, so
/// the output does not depend on the number of threads; after a failure no new run starts and
/// the first failure (in that order) is rethrown.
std::vector<RunRecord> run_all(const std::vector<sim::Scenario>& scenarios, const fs::path& out_dir,
                               std::optional<int> thin, unsigned jobs) {
  struct Pair {
    const sim::Scenario* sc;
    std::string name;
  };
  std::vector<Pair> pairs;
  for (const auto& sc : scenarios)
    for (const auto& name : sc.controller_names())
      pairs.push_back({&sc, name});
  std::vector<RunRecord> runs(pairs.size());
  std::vector<std::exception_ptr> errors(pairs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  const auto work = [&] {
    for (std::size_t i; !failed && (i = next++) < pairs.size();) {
      try {
        runs[i] = run_one(*pairs[i].sc, pairs[i].name, out_dir, thin.value_or(pairs[i].sc->thin));
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
    }
  };
  const unsigned n = std::max(1u, std::min<unsigned>(jobs, unsigned(pairs.size())));
  std::vector<std::thread> threads;
  for (unsigned k = 1; k < n; ++k)
    threads.emplace_back(work);
  work();
  for (auto& t : threads)
    t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return runs;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Closed-loop simulation of the glider's sliding-mode pitch and buoyancy control.\n"
      "Writes DIR/<scenario>_<controller>.csv (one row per control sample) and DIR/metrics.csv\n"
      "(and DIR/yos.csv for missions: one row per yo).\n"
      "Exit 0 when every run completes, 1 when a run fails or leaves the envelope, 2 on usage\n"
      "errors (bad option, unknown scenario, malformed scenario file, unwritable DIR)."};
  std::vector<std::string> scenarios;
  std::string controller = "all", mode, integrator, structure, out_dir = "out";
  std::optional<double> sample_time, outer_sample_time, duration;
  std::optional<int> thin;  // absent: each file's `thin` (1 unless the file says)
  bool list = false, continue_past = false;
  app.add_option("--scenario", scenarios,
                 "scenario NAME (looked up in $AUG_SCENARIO_PATH, then the source tree's and the "
                 "installed data/scenarios) or PATH to a .toml file; repeat "
                 "for several, or 'all' for every shipped scenario");
  app.add_option("--controller", controller,
                 "controller of the scenario file to run: stw, vgstw (or another name the file "
                 "defines), or all")
      ->capture_default_str();
  app.add_option(
         "--structure", structure,
         "cascade (pitch loop commands the mass position; [cascade.*] gains) or paper "
         "(the paper's single-loop law, sign corrected; [controllers.*] gains); default: the "
         "file's 'structure', cascade when absent")
      ->check(names_of<sim::Structure>());
  app.add_option("--mode", mode,
                 "sampled (zero-order hold, default of the shipped files) or continuous")
      ->check(names_of<sim::Mode>());
  app.add_option("--integrator", integrator, "plant integrator: rk4 or cvode (default: the file's)")
      ->check(names_of<sim::Integrator>());
  std::string pitch_reference;
  app.add_option("--pitch-reference", pitch_reference,
                 "shaped (theta_d ramps smoothly to the reference trim's pitch; the [reference] "
                 "shaping keys) or step (the paper's step at t = 0); default: the file's "
                 "'shaping', shaped when absent")
      ->check(CLI::IsMember({"shaped", "step"}));
  app.add_option("--sample-time", sample_time, "control sample time Ts [s] (default: the file's)");
  app.add_option("--outer-sample-time", outer_sample_time,
                 "the cascade's outer (pitch and buoyancy) sample time [s], a whole multiple of "
                 "Ts; the mass loop runs at Ts (default: the file's outer_sample_time)");
  app.add_option("--duration", duration, "simulated time [s] (default: the file's)");
  app.add_option("--out", out_dir, "output folder DIR")->capture_default_str();
  const unsigned cores = std::thread::hardware_concurrency();
  int jobs = cores > 0 ? int(cores) : 1;
  app.add_option("--jobs", jobs,
                 "runs (scenario, controller pairs) in parallel threads; the files are the same "
                 "for any N (default: the number of cores)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  app.add_option("--thin", thin,
                 "write every N-th row of the traces (metrics use all rows); default: the "
                 "scenario file's `thin` (1 unless it says, e.g. the hour-long missions)")
      ->check(CLI::Range(1, 1000000));
  app.add_flag("--continue-past-envelope", continue_past,
               "keep integrating after the first envelope exit until the state is no longer "
               "finite (the first exit is still reported)");
  app.add_flag("--list", list, "list the scenarios found and exit");
  bool list_columns = false;
  app.add_flag("--list-columns", list_columns,
               "print the trace columns (name, unit, meaning) as a Markdown table and exit");
  app.set_version_flag("--version", AUG_VERSION_STRING);
  if (const auto rc = apps::parse_command_line(app, argc, argv)) return *rc;
  apps::remove_temporaries_on_signal();  // SIGINT/SIGTERM: no *.partial left, exit 130/143

  if (list_columns) {
    std::printf("| column | unit | meaning |\n|---|---|---|\n");
    for (const auto& c : sim::Columns<sim::TraceRow>::list)
      std::printf("| %s | %s | %s |\n", c.name, c.unit, c.meaning);
    return 0;
  }
  const auto dirs = scenario_dirs(argv[0]);
  if (list) {
    for (const auto& [name, path] : list_scenarios(dirs)) {
      std::string desc;
      try {
        desc = apps::read_scenario_file(path).description;
      } catch (const std::exception& e) {
        desc = std::string("(invalid: ") + e.what() + ")";
      }
      std::printf("%-22s %s\n    %s\n", name.c_str(), path.c_str(), desc.c_str());
    }
    return 0;
  }
  if (scenarios.empty()) {
    std::cerr << "aug_sim: --scenario is required (try --list)\n" << app.help();
    return apps::kExitUsage;
  }
  if (std::find(scenarios.begin(), scenarios.end(), "all") != scenarios.end()) {
    scenarios.clear();
    for (const auto& entry : list_scenarios({dirs.begin(), dirs.end()}))
      scenarios.push_back(entry.first);
  }

  // Everything that can be refused is checked before the first simulation runs.
  std::vector<sim::Scenario> loaded;
  std::vector<fs::path> loaded_files;  // the file of each loaded scenario
  try {
    for (const auto& name : scenarios) {
      const auto path = find_scenario(name, dirs);
      if (!path) {
        std::string known;
        for (const auto& entry : list_scenarios(dirs))
          known += " " + entry.first;
        std::cerr << "aug_sim: unknown scenario '" << name << "' (known:" << known
                  << "; or give a path to a .toml file)\n";
        return apps::kExitUsage;
      }
      sim::Scenario sc = apps::read_scenario_file(*path);
      if (!mode.empty()) sc.loop.mode = *sim::parse_name<sim::Mode>(mode);
      if (!integrator.empty()) sc.integrator = *sim::parse_name<sim::Integrator>(integrator);
      if (!pitch_reference.empty()) sc.shape_pitch = pitch_reference == "shaped";
      if (sample_time) sc.loop.sample_time = *sample_time;
      if (outer_sample_time) sc.outer_sample_time = *outer_sample_time;
      if (duration) sc.loop.duration = *duration;
      sc.loop.continue_past_envelope = continue_past;
      if (const Status st = sc.loop.validate(); !st)
        throw std::invalid_argument(to_message(st.error()));
      if (const Result<int> n = sim::outer_decimation(sc); !n)
        throw std::invalid_argument("outer sample time " + std::to_string(n.error().value) +
                                    " s (outer_sample_time / --outer-sample-time) must be a "
                                    "whole multiple >= 1 of the sample time " +
                                    std::to_string(sc.loop.sample_time) + " s");
      if (sc.loop.mode == sim::Mode::continuous && sc.integrator == sim::Integrator::cvode)
        throw std::invalid_argument(
            apps::mode_integrator_conflict(*path, !mode.empty(), !integrator.empty()));
      if (!structure.empty()) sc.structure = *sim::parse_name<sim::Structure>(structure);
      const std::string structure_name(sim::name_of(sc.structure));
      if (sc.structure == sim::Structure::cascade && sc.cascades.empty())
        throw std::invalid_argument("scenario '" + sc.name + "' has no [cascade.*] controllers");
      if (sc.structure == sim::Structure::paper && sc.single_loops.empty())
        throw std::invalid_argument("scenario '" + sc.name +
                                    "' has no [controllers.*] controllers (structure paper)");
      if (controller != "all") {
        const auto other = [&](const auto& c) { return c.name != controller; };
        auto& cs = sc.single_loops;
        auto& cc = sc.cascades;
        cs.erase(std::remove_if(cs.begin(), cs.end(), other), cs.end());
        cc.erase(std::remove_if(cc.begin(), cc.end(), other), cc.end());
        if (sc.structure == sim::Structure::paper ? cs.empty() : cc.empty())
          throw std::invalid_argument("scenario '" + sc.name + "' has no controller '" +
                                      controller + "' for structure " + structure_name);
      }
      apps::check_trace_size(*path, sc, thin.value_or(sc.thin));
      apps::warn_late_events(*path, sc, std::cerr);
      loaded.push_back(std::move(sc));
      loaded_files.push_back(*path);
    }
    apps::check_distinct_outputs(loaded_files, loaded);
    apps::check_output_dir(out_dir);
  } catch (const std::exception& e) {
    std::cerr << "aug_sim: " << e.what() << "\n";
    return apps::kExitUsage;
  }

  std::vector<RunRecord> runs;
  try {
    runs = run_all(loaded, out_dir, thin, unsigned(jobs));
    apps::write_text_atomically(fs::path(out_dir) / "metrics.csv", metrics_csv(runs));
    if (std::any_of(runs.begin(), runs.end(), [](const RunRecord& r) { return r.mission; }))
      apps::write_text_atomically(fs::path(out_dir) / "yos.csv", yos_csv(runs));
  } catch (const std::exception& e) {
    std::cerr << "aug_sim: " << e.what() << "\n";
    return kExitRunFailed;
  }
  print_table(runs);
  for (const auto& r : runs)
    if (r.mission && r.result.status != sim::RunStatus::envelope &&
        r.result.status != sim::RunStatus::solver)
      std::printf(
          "%s %s: mission %s, %zu yos flown, %.0f m over ground, %.3g kJ/km, worst leg's "
          "glide-angle error %.3g deg\n",
          r.scenario.c_str(), r.controller.c_str(),
          r.mission_complete ? "complete" : "cut short by the duration", r.yos.size(),
          r.metrics.distance_ground, r.metrics.energy_per_km / 1000, r.metrics.leg_xi_error_max);
  std::printf("traces and metrics.csv written to %s\n", out_dir.c_str());
  const bool all_ok = std::all_of(runs.begin(), runs.end(), [](const RunRecord& r) {
    // A saturated or stalled run completed: its status warns, the exit code does not fail it.
    return r.result.status == sim::RunStatus::ok || r.result.status == sim::RunStatus::saturated ||
           r.result.status == sim::RunStatus::stalled;
  });
  return all_ok ? 0 : kExitRunFailed;
}

// SPDX-License-Identifier: MIT
// aug_sim: closed-loop simulation of the glider scenarios, writing one CSV trace per
// (scenario, controller) and a metrics table. See docs/aug_sim.md.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "aug/scenario/names.hpp"
#include "aug/version.hpp"
#include "aug_sim_cli.hpp"
#include "cli_parse.hpp"
#include "csv_writer.hpp"
#include "parallel_for.hpp"
#include "run_checks.hpp"
#include "run_scenario.hpp"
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
  // exists() with an error code: a name too long for a path is refused by the caller, not thrown
  // as a filesystem_error quoting the whole path.
  const auto exists = [&](const fs::path& p) {
    std::error_code ec;
    const bool e = fs::exists(p, ec);
    if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
      throw std::invalid_argument("--scenario " + apps::shown(arg) + ": " + ec.message());
    return e;
  };
  if (is_path) return exists(arg) ? std::optional<fs::path>(arg) : std::nullopt;
  for (const auto& d : dirs) {
    const fs::path p = d / (arg + ".toml");
    if (exists(p)) return p;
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
  const sim::RunOutcome out =
      apps::run_scenario(sc, name, [&](const sim::TraceRow& r) { trace.add(r); });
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
  apps::parallel_for(0, pairs.size(), jobs, [&](std::size_t i) {
    runs[i] = run_one(
        *pairs[i].sc, pairs[i].name, out_dir,
        sim::recording_thin(pairs[i].sc->loop.sample_time, thin.value_or(pairs[i].sc->thin)));
  });
  return runs;
}

}  // namespace

int main(int argc, char** argv) {
  apps::SimOptions opt;
  const auto app_ptr = apps::make_sim_cli(opt);
  CLI::App& app = *app_ptr;
  if (const auto rc = apps::parse_command_line(app, argc, argv)) return *rc;
  try {
    apps::check_sim_options(app, opt);
  } catch (const std::exception& e) {
    std::cerr << "aug_sim: " << e.what() << "\n";
    return apps::kExitUsage;
  }
  apps::remove_temporaries_on_signal();  // SIGINT/SIGTERM: no *.partial left, exit 130/143

  if (opt.list_columns) {
    std::printf("| column | unit | meaning |\n|---|---|---|\n");
    for (const auto& c : sim::Columns<sim::TraceRow>::list)
      std::printf("| %s | %s | %s |\n", c.name, c.unit, c.meaning);
    return 0;
  }
  const auto dirs = scenario_dirs(argv[0]);
  if (opt.list) {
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
  if (opt.scenarios.empty()) {
    std::cerr << "aug_sim: --scenario is required (try --list)\n" << app.help();
    return apps::kExitUsage;
  }
  if (std::find(opt.scenarios.begin(), opt.scenarios.end(), "all") != opt.scenarios.end()) {
    opt.scenarios.clear();
    for (const auto& entry : list_scenarios({dirs.begin(), dirs.end()}))
      opt.scenarios.push_back(entry.first);
  }

  // Everything that can be refused is checked before the first simulation runs.
  std::vector<sim::Scenario> loaded;
  std::vector<fs::path> loaded_files;  // the file of each loaded scenario
  try {
    for (const auto& name : opt.scenarios) {
      const auto path = find_scenario(name, dirs);
      if (!path) {
        std::string known;
        for (const auto& entry : list_scenarios(dirs))
          known += " " + entry.first;
        std::cerr << "aug_sim: unknown scenario " << apps::shown(name) << " (known:" << known
                  << "; or give a path to a .toml file)\n";
        return apps::kExitUsage;
      }
      sim::Scenario sc = apps::read_scenario_file(*path);
      apps::prepare_run(sc, *path, opt, std::cerr);
      loaded.push_back(std::move(sc));
      loaded_files.push_back(*path);
    }
    apps::check_distinct_outputs(loaded_files, loaded);
    apps::check_output_dir(opt.out_dir);
  } catch (const std::exception& e) {
    std::cerr << "aug_sim: " << e.what() << "\n";
    return apps::kExitUsage;
  }

  std::vector<RunRecord> runs;
  try {
    runs = run_all(loaded, opt.out_dir, opt.thin, unsigned(opt.jobs));
    apps::write_text_atomically(fs::path(opt.out_dir) / "metrics.csv", metrics_csv(runs));
    if (std::any_of(runs.begin(), runs.end(), [](const RunRecord& r) { return r.mission; }))
      apps::write_text_atomically(fs::path(opt.out_dir) / "yos.csv", yos_csv(runs));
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
  std::printf("traces and metrics.csv written to %s\n", opt.out_dir.c_str());
  const bool all_ok = std::all_of(runs.begin(), runs.end(), [](const RunRecord& r) {
    // A saturated, stalled or off-target run completed: its status warns, the exit code does
    // not fail it.
    return r.result.status == sim::RunStatus::ok || r.result.status == sim::RunStatus::saturated ||
           r.result.status == sim::RunStatus::stalled ||
           r.result.status == sim::RunStatus::off_target ||
           r.result.status == sim::RunStatus::low_margin;
  });
  return all_ok ? 0 : kExitRunFailed;
}

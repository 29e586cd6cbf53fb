// SPDX-License-Identifier: MIT
#pragma once
// The glider as a plant of aug_sim (apps/sim_main.hpp): its scenario files, its runs and trace
// rows, metrics.csv, yos.csv, the printed table and mission lines, and which run statuses fail
// the exit code. docs/development.md "Adding a plant" lists what a plant's app type provides.

#include <cstdio>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "aug/scenario/names.hpp"
#include "aug_sim_cli.hpp"
#include "csv_writer.hpp"
#include "run_scenario.hpp"
#include "scenario_file.hpp"

namespace aug::apps {

namespace glider_app_detail {
inline std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s)
    q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
}  // namespace glider_app_detail

struct GliderApp {
  static constexpr const char* name = "glider";
  using Scenario = sim::Scenario;

  /// One (scenario, controller) run.
  struct Record {
    std::string scenario, structure, controller, integrator, mode;
    sim::RunResult result;
    sim::Metrics metrics;
    bool reference_clipped = false;
    bool mission = false, mission_complete = false;
    std::vector<sim::YoStats> yos;
  };

  static Scenario read(const std::filesystem::path& path) { return read_scenario_file(path); }
  static std::string description(const Scenario& sc) { return sc.description; }
  static void prepare(Scenario& sc, const std::filesystem::path& file, const SimOptions& o,
                      std::ostream& warn) {
    prepare_run(sc, file, o, warn);
  }
  static std::vector<std::string> controllers(const Scenario& sc) { return sc.controller_names(); }
  /// The trace's thinning: --thin, or the file's `thin`.
  static int thin(const Scenario& sc, std::optional<int> cli) {
    return sim::recording_thin(sc.loop.sample_time, cli.value_or(sc.thin));
  }

  /// Flies controller `ctrl` of `sc`, every `every`-th trace row streamed to `out`.
  static Record run_one(const Scenario& sc, const std::string& ctrl, std::ostream& out, int every) {
    CsvTraceWriter<sim::TraceRow> trace(out, every);
    Record rec;
    rec.scenario = sc.name;
    rec.structure = sim::name_of(sc.structure);
    rec.controller = ctrl;
    rec.integrator = sim::name_of(sc.integrator);
    rec.mode = sim::name_of(sc.loop.mode);
    rec.reference_clipped = sc.reference_clipped;
    const sim::RunOutcome o = run_scenario(sc, ctrl, [&](const sim::TraceRow& r) { trace.add(r); });
    rec.result = o.result;
    rec.metrics = o.metrics;
    rec.mission = sc.mission.active;
    rec.mission_complete = o.mission_complete;
    rec.yos = o.yos;
    trace.finish();
    return rec;
  }

  /// --list-columns: the trace columns as a Markdown table.
  static void print_columns() {
    std::printf("| column | unit | meaning |\n|---|---|---|\n");
    for (const auto& c : sim::Columns<sim::TraceRow>::list)
      std::printf("| %s | %s | %s |\n", c.name, c.unit, c.meaning);
  }

  static std::string metrics_csv(const std::vector<Record>& runs) {
    using glider_app_detail::csv_field;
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
        append_number(out, v);
      }
      for (const auto& c : sim::Columns<sim::Metrics>::list) {
        out += ',';
        append_number(out, r.metrics.*c.value);
      }
      out += '\n';
    }
    return out;
  }

  /// yos.csv, when a run flew a mission: one row per yo and run (docs/metrics.md).
  static void write_outputs(const std::vector<Record>& runs, const std::filesystem::path& dir) {
    bool mission = false;
    for (const auto& r : runs)
      mission = mission || r.mission;
    if (!mission) return;
    using glider_app_detail::csv_field;
    std::string out = "scenario,controller,integrator";
    for (const auto& c : sim::Columns<sim::YoStats>::list)
      out += std::string(",") + c.name;
    out += '\n';
    for (const auto& r : runs) {
      for (const auto& y : r.yos) {
        out += csv_field(r.scenario) + "," + r.controller + "," + r.integrator;
        for (const auto& c : sim::Columns<sim::YoStats>::list) {
          out += ',';
          append_number(out, c.get(y));
        }
        out += '\n';
      }
    }
    write_text_atomically(dir / "yos.csv", out);
  }

  /// The table of the runs and a line per mission.
  static void print(const std::vector<Record>& runs) {
    std::printf("%-20s %-7s %-6s %-5s %8s %9s %10s %9s %10s %10s %10s %10s  %s\n", "scenario",
                "struct", "ctrl", "integ", "t_end[s]", "th_ts[s]", "th_sse[deg]", "mem_ts[s]",
                "mem_sse[kg]", "s1_band", "s2_band", "TV(w1)", "status");
    const double deg = 180.0 / 3.14159265358979323846;
    for (const auto& r : runs) {
      const sim::Metrics& m = r.metrics;
      std::printf("%-20s %-7s %-6s %-5s %8.3f %9.3f %10.4g %9.3f %10.3g %10.3g %10.3g %10.4g  %s\n",
                  r.scenario.c_str(), r.structure.c_str(), r.controller.c_str(),
                  r.integrator.c_str(), r.result.t_end, m.theta_settling_time, m.theta_sse * deg,
                  m.m_em_settling_time, m.m_em_sse, m.s1_band, m.s2_band, m.w1_total_variation,
                  status_text(r.result).c_str());
    }
    for (const auto& r : runs)
      if (r.mission && r.result.status != sim::RunStatus::envelope &&
          r.result.status != sim::RunStatus::solver)
        std::printf(
            "%s %s: mission %s, %zu yos flown, %.0f m over ground, %.3g kJ/km, worst leg's "
            "glide-angle error %.3g deg\n",
            r.scenario.c_str(), r.controller.c_str(),
            r.mission_complete ? "complete" : "cut short by the duration", r.yos.size(),
            r.metrics.distance_ground, r.metrics.energy_per_km / 1000, r.metrics.leg_xi_error_max);
  }

  /// A saturated, stalled, off-target or low-margin run completed: its status warns, the exit
  /// code does not fail it.
  static bool failed(const Record& r) {
    using S = sim::RunStatus;
    const S s = r.result.status;
    return !(s == S::ok || s == S::saturated || s == S::stalled || s == S::off_target ||
             s == S::low_margin);
  }

 private:
  static std::string status_text(const sim::RunResult& r) {
    return r.status == sim::RunStatus::ok ? "ok" : r.reason;
  }
};

}  // namespace aug::apps

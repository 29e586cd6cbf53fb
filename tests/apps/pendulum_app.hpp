// SPDX-License-Identifier: MIT
#pragma once
// The pendulum of tests/support/pendulum.hpp as a plant of aug_sim (apps/sim_main.hpp): the worked
// example of docs/development.md "Adding a plant". Its scenario file (plant_type = "pendulum",
// tests/apps/scenario_fixtures/pendulum.toml) gives the run, the reference, the controller's
// gains, the pendulum and its world; every key is checked as the glider's are
// (apps/toml_section.hpp). One controller, "stw"; its metrics: the final error, the settling time
// and the largest torque.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../support/pendulum.hpp"
#include "aug/core/error_message.hpp"
#include "aug/scenario/scenario.hpp"
#include "aug_sim_cli.hpp"
#include "csv_writer.hpp"
#include "toml_section.hpp"

namespace pendulum {

struct Scenario {
  std::string name, description;
  aug::sim::LoopOptions loop;
  int thin = 0;  ///< 0: one row per 0.1 s (aug::sim::recording_thin)
  Params params;
  World world;
  double phi0 = 0;       ///< initial angle [rad]
  double phi_d = 1;      ///< reference [rad]
  double c = 2;          ///< sliding surface s = c e + e_dot [1/s]
  double lipschitz = 4;  ///< super-twisting gains for this bound of the disturbance's rate
  double band = 0.02;    ///< settling band, a fraction of the step
  std::vector<std::string> controllers{"stw"};
};

struct App {
  static constexpr const char* name = "pendulum";
  using Scenario = pendulum::Scenario;

  struct Record {
    std::string scenario, controller;
    aug::sim::RunResult result;
    double final_error = 0;  ///< |phi - phi_d| at the last sample [rad]
    double settling_time = std::numeric_limits<double>::quiet_NaN();  ///< within the band [s]
    double max_torque = 0;                                            ///< largest |torque| [N m]
  };

  static Scenario read(const std::filesystem::path& path) {
    using aug::apps::Section;
    const std::string file = path.string();
    const toml::table root = aug::apps::parse_scenario_toml(file);
    Section top(root, "", file);
    Scenario sc;
    sc.name = path.stem().string();
    if (top.text("plant_type", name) != name)
      top.fail("plant_type", "the pendulum's reader reads only \"pendulum\" files");
    sc.description = top.text("description", "");
    sc.loop.duration = top.positive("duration", 0, true);
    sc.loop.sample_time = top.positive("sample_time", 0, true);
    if (top.has("thin")) sc.thin = int(top.whole("thin", 1, 1, 1000000));
    sc.loop.rk4_substeps = int(top.whole("rk4_substeps", 1, 1, 1000));
    sc.phi0 = top.number("phi0", sc.phi0);
    sc.phi_d = top.number("phi_d", sc.phi_d);
    sc.c = top.positive("c", sc.c);
    sc.lipschitz = top.positive("lipschitz", sc.lipschitz);
    if (sc.phi_d == sc.phi0) top.fail("phi_d", "must differ from phi0 (the step settles)");
    auto p = top.section("pendulum");
    sc.params.g_over_l = p.number("g_over_l", sc.params.g_over_l);
    sc.params.damping = p.number("damping", sc.params.damping);
    sc.params.inertia = p.positive("inertia", sc.params.inertia);
    p.done();
    auto w = top.section("world");
    sc.world.torque_amplitude = w.number("torque_amplitude", 0);
    sc.world.torque_omega = w.number("torque_omega", 0);
    sc.world.event_time = w.number("event_time", -1);
    sc.world.inertia_factor = w.positive("inertia_factor", 1);
    sc.world.phi_max = w.positive("phi_max", sc.world.phi_max);
    sc.world.rate_max = w.positive("rate_max", sc.world.rate_max);
    w.done();
    top.done();
    return sc;
  }

  static std::string description(const Scenario& sc) { return sc.description; }

  /// The options that apply to the pendulum; a glider-only option is refused (exit 2).
  static void prepare(Scenario& sc, const std::filesystem::path& file,
                      const aug::apps::SimOptions& o, std::ostream&) {
    const auto refuse = [&](bool given, const char* option) {
      if (given)
        throw std::invalid_argument(file.string() + ": " + option +
                                    " does not apply to plant pendulum");
    };
    refuse(!o.structure.empty(), "--structure");
    refuse(!o.mode.empty(), "--mode");
    refuse(!o.integrator.empty(), "--integrator");
    refuse(!o.pitch_reference.empty(), "--pitch-reference");
    refuse(o.outer_sample_time.has_value(), "--outer-sample-time");
    if (o.sample_time) sc.loop.sample_time = *o.sample_time;
    if (o.duration) sc.loop.duration = *o.duration;
    sc.loop.continue_past_envelope = o.continue_past;
    if (const aug::Status st = sc.loop.validate(); !st)
      throw std::invalid_argument(file.string() + ": " + aug::to_message(st.error()));
    if (o.controller != "all" && o.controller != "stw")
      throw std::invalid_argument("scenario '" + sc.name + "' has no controller " +
                                  aug::apps::shown(o.controller) + " (pendulum: stw)");
  }

  static std::vector<std::string> controllers(const Scenario& sc) { return sc.controllers; }
  static int thin(const Scenario& sc, std::optional<int> cli) {
    return aug::sim::recording_thin(sc.loop.sample_time, cli.value_or(sc.thin));
  }

  static Record run_one(const Scenario& sc, const std::string& ctrl, std::ostream& out, int every) {
    Plant plant(sc.params, sc.world);
    const auto gains =
        aug::control::SuperTwistingParams<double>::from_lipschitz_bound(sc.lipschitz).value();
    Controller loop(sc.c, sc.params, gains);
    aug::apps::CsvTraceWriter<Row> trace(out, every);
    Record rec;
    rec.scenario = sc.name;
    rec.controller = ctrl;
    const double band = sc.band * std::abs(sc.phi_d - sc.phi0);
    bool inside = false;  // since rec.settling_time
    rec.result =
        aug::sim::simulate(plant, loop, State(sc.phi0, 0.0), Reference{sc.phi_d}, sc.loop,
                           aug::sim::Rk4PlantIntegrator{sc.loop.rk4_substeps}, [&](const Row& r) {
                             trace.add(r);
                             rec.final_error = std::abs(r.phi - sc.phi_d);
                             rec.max_torque = std::max(rec.max_torque, std::abs(r.torque));
                             const bool in = rec.final_error <= band;
                             if (in && !inside) rec.settling_time = r.t;
                             if (!in) rec.settling_time = std::numeric_limits<double>::quiet_NaN();
                             inside = in;
                           });
    trace.finish();
    return rec;
  }

  static void print_columns() {
    std::printf("| column | unit | meaning |\n|---|---|---|\n");
    for (const auto& c : aug::sim::Columns<Row>::list)
      std::printf("| %s | %s | %s |\n", c.name, c.unit, c.meaning);
  }

  static std::string metrics_csv(const std::vector<Record>& runs) {
    std::string out = "scenario,controller,status,t_end,final_error,settling_time,max_torque\n";
    for (const auto& r : runs) {
      out += r.scenario + "," + r.controller + "," + status(r);
      for (double v : {r.result.t_end, r.final_error, r.settling_time, r.max_torque}) {
        out += ',';
        aug::apps::append_number(out, v);
      }
      out += '\n';
    }
    return out;
  }

  static void write_outputs(const std::vector<Record>&, const std::filesystem::path&) {}

  static void print(const std::vector<Record>& runs) {
    std::printf("%-20s %-6s %8s %12s %9s  %s\n", "scenario", "ctrl", "t_end[s]", "error[rad]",
                "ts[s]", "status");
    for (const auto& r : runs)
      std::printf("%-20s %-6s %8.3f %12.3g %9.3f  %s\n", r.scenario.c_str(), r.controller.c_str(),
                  r.result.t_end, r.final_error, r.settling_time, status(r).c_str());
  }

  /// Any status but ok (the pendulum's runs end ok or leave its envelope) fails the exit code.
  static bool failed(const Record& r) { return r.result.status != aug::sim::RunStatus::ok; }

 private:
  static std::string status(const Record& r) {
    return r.result.status == aug::sim::RunStatus::ok ? "ok" : r.result.reason;
  }
};

}  // namespace pendulum

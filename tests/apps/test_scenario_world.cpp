// SPDX-License-Identifier: MIT
// The scenario reader's world sections: [ocean].
#include <unistd.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../../apps/scenario_file.hpp"
#include "../support/scratch.hpp"
#include "run_scenario.hpp"

namespace {
namespace fs = std::filesystem;
using aug::apps::read_scenario_file;
using aug::apps::ScenarioError;

const std::string kMinimal = R"(duration = 0.2
structure = "paper"
[initial]
glide_angle = -25.0
[reference]
glide_angle = 25.0
[controllers.stw]
algorithm = "stw"
c1 = 1.4
[controllers.stw.pitch]
k1 = 9.0
k2 = 0.1
[controllers.stw.buoyancy]
k1 = 1.8
k2 = 0.004
)";

/// Writes the minimal scenario plus `extra` to a scratch file and returns its path.
fs::path scenario_with(const std::string& extra, const std::string& stem = "world") {
  const fs::path dir = aug::test::scratch_path("scenario_world");
  fs::create_directories(dir);
  const fs::path file = dir / (stem + ".toml");
  std::ofstream(file) << kMinimal << extra;
  return file;
}

std::string error_of(const std::string& extra) {
  try {
    read_scenario_file(scenario_with(extra));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("[ocean]: absent, still water of the reference density", "[apps][scenario][ocean]") {
  const auto sc = read_scenario_file(scenario_with(""));
  CHECK_FALSE(sc.loop.ocean.active());
  CHECK(sc.loop.ocean.rho_ref == 1025);
}

TEST_CASE("[ocean]: every key is read", "[apps][scenario][ocean]") {
  const auto sc = read_scenario_file(scenario_with(R"(
[ocean]
rho = 1024.0
profile = "thermocline"
rho_surface = 1023.0
d_rho = 3.0
z_c = 40.0
width = 8.0
change_rho = 1.0
change_start = 100.0
change_duration = 100.0
compressibility = 4.4e-10
thermal_expansion = 7e-5
d_temperature = -8.0
[ocean.vertical_velocity]
amplitude = 0.05
wavelength = 80.0
period = 300.0
phase_deg = 90.0
)"));
  const auto& o = sc.loop.ocean;
  CHECK(o.rho_ref == 1024);
  CHECK(o.profile == aug::sim::DensityProfile::thermocline);
  CHECK(o.rho_surface == 1023);
  CHECK(o.d_rho == 3);
  CHECK(o.z_c == 40);
  CHECK(o.width == 8);
  CHECK(o.change_rho == 1);
  CHECK(o.change_start == 100);
  CHECK(o.change_duration == 100);
  CHECK(o.compressibility == 4.4e-10);
  CHECK(o.thermal_expansion == 7e-5);
  CHECK(o.d_temperature == -8);
  CHECK(o.vertical.amplitude == 0.05);
  CHECK(o.vertical.wavelength == 80);
  CHECK(o.vertical.period == 300);
  CHECK(o.vertical.phase == Approx(3.14159265358979323846 / 2));
}

TEST_CASE("[ocean]: a density table and a seeded phase", "[apps][scenario][ocean]") {
  const auto sc = read_scenario_file(scenario_with(R"(
[ocean]
profile = "table"
[[ocean.density]]
depth = 0.0
rho = 1024.0
[[ocean.density]]
depth = 100.0
rho = 1026.0
[ocean.vertical_velocity]
amplitude = 0.02
seed = 3
)"));
  const auto& o = sc.loop.ocean;
  REQUIRE(o.table.size() == 2);
  CHECK(o.rho(0, 50) == Approx(1025));
  CHECK(o.vertical.phase == aug::sim::seeded_phase(3));
}

TEST_CASE("[ocean]: errors name the key", "[apps][scenario][ocean]") {
  CHECK_THAT(error_of("[ocean]\nrhoo = 1.0\n"),
             Catch::Contains("key 'ocean.rhoo'") && Catch::Contains("unknown key"));
  CHECK_THAT(error_of("[ocean]\nprofile = \"tanh\"\n"),
             Catch::Contains("ocean.profile") && Catch::Contains("thermocline"));
  CHECK_THAT(error_of("[ocean]\nz_c = 3.0\n"),
             Catch::Contains("ocean.z_c") && Catch::Contains("thermocline"));
  CHECK_THAT(error_of("[[ocean.density]]\ndepth = 0.0\nrho = 1025.0\n"),
             Catch::Contains("ocean.density") && Catch::Contains("table"));
  CHECK_THAT(error_of("[ocean]\nprofile = \"table\"\n"),
             Catch::Contains("ocean.density") && Catch::Contains("at least 2"));
  CHECK_THAT(error_of("[ocean]\nprofile = \"table\"\n[[ocean.density]]\ndepth = 0.0\n"),
             Catch::Contains("ocean.density[0].rho") && Catch::Contains("missing"));
  CHECK_THAT(error_of("[ocean]\nchange_duration = -1.0\n"),
             Catch::Contains("ocean.change_duration") && Catch::Contains(">= 0"));
  CHECK_THAT(error_of("[ocean.vertical_velocity]\namplitude = 0.05\nwavelength = 0.0\n"),
             Catch::Contains("ocean.vertical_velocity.wavelength"));
  CHECK_THAT(error_of("[ocean.vertical_velocity]\namplitude = 0.05\nseed = 1\nphase_deg = 3.0\n"),
             Catch::Contains("ocean.vertical_velocity.seed") && Catch::Contains("not both"));
}

namespace {
const fs::path kShipped = fs::path(AUG_SOURCE_DIR) / "data" / "scenarios";

struct Flight {
  aug::sim::RunOutcome out;
  std::vector<aug::sim::TraceRow> rows;  // every 100th row
};
Flight fly(const std::string& scenario, const std::string& controller = "stw") {
  Flight f;
  long k = 0;
  f.out = aug::apps::run_scenario(read_scenario_file(kShipped / (scenario + ".toml")), controller,
                                  [&](const aug::sim::TraceRow& r) {
                                    if (k++ % 100 == 0) f.rows.push_back(r);
                                  });
  return f;
}
}  // namespace

TEST_CASE("[guidance] and [stall] are read", "[apps][scenario][guidance]") {
  const auto sc = read_scenario_file(scenario_with(R"(
[guidance]
vertical_speed = 0.1
k_p = 2.0
k_i = 0.1
tau = 3.0
delta_max = 0.2
[stall]
speed_fraction = 0.4
time = 20.0
)"));
  CHECK(sc.guided);
  CHECK(sc.guidance.z_dot_command == -0.1);  // the reference climbs: a negative depth rate
  CHECK(sc.guidance.k_p == 2.0);
  CHECK(sc.guidance.k_i == 0.1);
  CHECK(sc.guidance.tau == 3.0);
  CHECK(sc.guidance.delta_max == 0.2);
  CHECK(sc.stall_speed_fraction == 0.4);
  CHECK(sc.stall_time == 20.0);
  CHECK_FALSE(read_scenario_file(scenario_with("")).guided);
  CHECK_THAT(error_of("[guidance]\nk_p = 1.0\n"),
             Catch::Contains("guidance.vertical_speed") && Catch::Contains("missing"));
  CHECK_THAT(error_of("[guidance]\nvertical_speed = 0.1\nk_p = -1.0\n"),
             Catch::Contains("guidance.k_p"));
  CHECK_THAT(error_of("[stall]\nspeed_fraction = 1.5\n"), Catch::Contains("stall.speed_fraction"));
}

TEST_CASE("density ramp without guidance: the dive stalls and the run says so",
          "[apps][scenario][ocean][stall]") {
  const Flight f = fly("density_ramp_no_guidance");
  INFO(f.out.result.reason);
  CHECK(f.out.result.status == aug::sim::RunStatus::stalled);
  CHECK(std::string(f.out.result.reason).rfind("stalled: ", 0) == 0);
  CHECK(f.out.result.t_end == Approx(600));  // completed
  CHECK(std::isfinite(f.out.metrics.stalled_time));
  CHECK(f.out.metrics.speed_min < 0.05);
  CHECK(f.out.metrics.depth_rate_mean < 0.02);  // 12.7 cm/s before the change
  CHECK(f.out.metrics.theta_sse < 1e-3);        // while the pitch looks perfect
}

TEST_CASE("density ramp with guidance: the depth rate is back within 1 cm/s within 2 minutes",
          "[apps][scenario][ocean][guidance]") {
  const Flight f = fly("density_ramp");
  INFO(f.out.result.reason);
  CHECK(f.out.result.status == aug::sim::RunStatus::ok);
  const double cmd = 0.127, change_start = 100;
  double worst = 0, last_out = 0;
  for (const auto& r : f.rows) {
    const double e = std::abs(r.z_dot - cmd);
    worst = std::max(worst, e);
    if (e > 0.01) last_out = r.t;
  }
  INFO("max |z_dot - command| " << worst << " m/s; last outside 1 cm/s at t = " << last_out);
  CHECK(last_out <= change_start + 120);
  CHECK(f.out.metrics.depth_rate_error < 1e-3);
  CHECK_FALSE(std::isfinite(f.out.metrics.stalled_time));
  CHECK(f.out.metrics.speed_min > 0.2);
}

TEST_CASE("internal wave of 5 cm/s: glide angle through the water within 2 deg, no stall",
          "[apps][scenario][ocean]") {
  const Flight f = fly("internal_wave");
  INFO(f.out.result.reason);
  CHECK(f.out.result.status == aug::sim::RunStatus::ok);
  double worst = 0, w_max = 0;
  for (const auto& r : f.rows) {
    worst = std::max(worst, std::abs(r.xi - (-25 * 3.14159265358979323846 / 180)));
    w_max = std::max(w_max, std::abs(r.w_water));
  }
  CHECK(w_max > 0.049);  // the glider met the whole wave
  CHECK(worst < 2 * 3.14159265358979323846 / 180);
  CHECK_FALSE(std::isfinite(f.out.metrics.stalled_time));
}

namespace {
const std::string kCascade = R"(duration = 0.2
[initial]
glide_angle = -25.0
[reference]
glide_angle = 25.0
[cascade.stw]
algorithm = "stw"
c1 = 0.2
c_r = 10.0
[cascade.stw.outer]
k1 = 0.1
k2 = 0.05
[cascade.stw.inner]
k1 = 4.0
k2 = 8.0
[cascade.stw.buoyancy]
k1 = 0.85
k2 = 0.35
)";
std::string cascade_error_of(const std::string& extra) {
  const fs::path dir = aug::test::scratch_path("scenario_world");
  fs::create_directories(dir);
  const fs::path file = dir / "servo.toml";
  std::ofstream(file) << kCascade << extra;
  try {
    read_scenario_file(file);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}
const std::string kServo = R"(
[actuators]
model = "servo"
r_p1_max = 0.025
r_p1_dot_max = 0.00254
m_b_min = 0.75
m_b_max = 1.25
)";
}  // namespace

TEST_CASE("[actuators] model: ideal by default, servo keys read", "[apps][scenario][actuators]") {
  const auto ideal = read_scenario_file(scenario_with(""));
  CHECK_FALSE(ideal.loop.actuators.servo());
  const fs::path dir = aug::test::scratch_path("scenario_world");
  const fs::path file = dir / "servo_keys.toml";
  std::ofstream(file) << kCascade << kServo
                      << "mass_deadband = 0.0012\nmass_backlash = 0.0005\npump_deadband = 20.0\n"
                         "[[actuators.pump_table]]\ndepth = 0.0\nrate = 32.0\n"
                         "[[actuators.pump_table]]\ndepth = 200.0\nrate = 4.0\n";
  const auto sc = read_scenario_file(file);
  const auto& a = sc.loop.actuators;
  CHECK(a.servo());
  CHECK(a.mass_speed == 0.00254);
  CHECK(a.r_p1_max == 0.025);
  CHECK(a.mass_deadband == 0.0012);
  CHECK(a.mass_backlash == 0.0005);
  CHECK(a.pump_deadband == 20.0);
  REQUIRE(a.pump_rates.size() == 2);
  CHECK(a.pump_rate(100) == Approx(18));
  CHECK(a.m_b_min == 0.75);
  CHECK(a.m_b_max == 1.25);
  // The servo flies r_ref and m_b_d: the inner and buoyancy output limits do not apply.
  CHECK(std::isinf(sc.cascades[0].params.w1_max));
  CHECK(sc.cascades[0].params.r_p1_max == 0.025);  // a servo stops at its setpoint: whole range
}

TEST_CASE("[actuators] servo: errors name the key", "[apps][scenario][actuators]") {
  CHECK_THAT(cascade_error_of(kServo + "model2 = 1\n"),
             Catch::Contains("actuators.model2") && Catch::Contains("unknown key"));
  CHECK_THAT(cascade_error_of("[actuators]\nmodel = \"fast\"\n"),
             Catch::Contains("actuators.model") && Catch::Contains("ideal, servo"));
  CHECK_THAT(cascade_error_of("[actuators]\nmass_deadband = 0.001\n"),
             Catch::Contains("actuators.mass_deadband") && Catch::Contains("servo"));
  CHECK_THAT(cascade_error_of(kServo + "mass_deadband = -0.001\n"),
             Catch::Contains("actuators.mass_deadband") && Catch::Contains(">= 0"));
  CHECK_THAT(cascade_error_of(kServo + "mass_backlash = 0.03\n"),
             Catch::Contains("actuators.mass_backlash"));
  CHECK_THAT(cascade_error_of(kServo + "pump_rate = 0.0\n"),
             Catch::Contains("actuators.pump_rate") && Catch::Contains("> 0"));
  CHECK_THAT(cascade_error_of(kServo + "[[actuators.pump_table]]\ndepth = 10.0\nrate = 4.0\n"
                                       "[[actuators.pump_table]]\ndepth = 5.0\nrate = 4.0\n"),
             Catch::Contains("actuators.pump_table") && Catch::Contains("increase"));
  CHECK_THAT(cascade_error_of(kServo + "pump_rate = 4.0\n[[actuators.pump_table]]\ndepth = 0.0\n"
                                       "rate = 4.0\n"),
             Catch::Contains("actuators.pump_table") && Catch::Contains("not both"));
  CHECK_THAT(error_of(kServo), Catch::Contains("actuators.model") && Catch::Contains("cascade"));
}

TEST_CASE("Slocum-like servo actuators: -25 -> +25 deg settles, then the drives stay still",
          "[apps][scenario][actuators]") {
  for (const char* c : {"stw", "vgstw"}) {
    const Flight f = fly("slocum_manoeuvre", c);
    INFO(c << ": " << f.out.result.reason);
    CHECK(f.out.result.status == aug::sim::RunStatus::ok);
    CHECK(f.out.metrics.theta_settling_time < 40);
    CHECK(f.out.metrics.xi_settling_time < 40);
    // The targets as aug measures them: <= 1 mm/min and <= 1 pump switch/min after settling.
    CHECK(f.out.metrics.mass_settled_travel_rate <= 1e-3);
    CHECK(f.out.metrics.pump_switch_rate <= 1);
    double top_speed = 0, moved_after = 0, r_max = 0;
    int pump_switches = 0, last_sign = 0;
    const aug::sim::TraceRow* prev = nullptr;
    for (const auto& r : f.rows) {
      top_speed = std::max(top_speed, std::abs(r.x[aug::state::r_p1_dot]));
      r_max = std::max(r_max, std::abs(r.x[aug::state::r_p1]));
      if (r.t >= 60 && prev) {
        moved_after += std::abs(r.x[aug::state::r_p1] - prev->x[aug::state::r_p1]);
        const int s = (r.u_b > 0) - (r.u_b < 0);
        pump_switches += s != last_sign;
        last_sign = s;
      }
      prev = &r;
    }
    CHECK(top_speed <= 2.54e-3 * (1 + 1e-9));                    // never faster than the drive
    CHECK(r_max <= 0.025 + 1e-12);                               // within its range
    CHECK(moved_after < 1e-3 * (f.out.result.t_end - 60) / 60);  // <= 1 mm/min after settling
    CHECK(pump_switches <= 1);
  }
}

TEST_CASE("Slocum-like deep pump: the density-ramp dive holds its depth rate within 1 cm/s",
          "[apps][scenario][actuators][guidance]") {
  const Flight f = fly("slocum_density_ramp");
  INFO(f.out.result.reason);
  CHECK(f.out.result.status == aug::sim::RunStatus::ok);
  double worst = 0, last_out = 0, top_rate = 0;
  const aug::sim::TraceRow* prev = nullptr;
  for (const auto& r : f.rows) {
    const double e = std::abs(r.z_dot - 0.127);
    worst = std::max(worst, e);
    if (e > 0.01) last_out = r.t;
    if (prev)  // ballast rate between rows 0.1 s apart: never beyond the 4 cm^3/s pump
      top_rate = std::max(
          top_rate, std::abs(r.x[aug::state::m_b] - prev->x[aug::state::m_b]) / (r.t - prev->t));
    prev = &r;
  }
  INFO("max |z_dot - command| " << worst << " m/s");
  CHECK(last_out <= 100 + 120);
  CHECK(top_rate <= 4 * 1025e-6 * (1 + 1e-9));
  CHECK_FALSE(std::isfinite(f.out.metrics.stalled_time));
}

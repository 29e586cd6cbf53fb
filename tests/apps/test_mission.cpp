// SPDX-License-Identifier: MIT
// Missions: the shipped sawtooth flies its yos with both algorithms and both plant
// integrators, each leg's glide angle on its reference after the transient; bad [mission] input
// is refused naming the key.
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../../apps/scenario_file.hpp"
#include "../support/sanitizer.hpp"
#include "../support/scratch.hpp"
#include "run_scenario.hpp"

namespace {
namespace fs = std::filesystem;
using aug::apps::read_scenario_file;
using aug::apps::ScenarioError;
using aug::sim::RunStatus;

const fs::path kScenarios = fs::path(AUG_SOURCE_DIR) / "data" / "scenarios";

std::string sawtooth_text() {
  std::ifstream in(kScenarios / "sawtooth.toml");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The sawtooth with the line starting `key =` replaced by `line` (or appended to [mission]).
fs::path sawtooth_with(const std::string& key, const std::string& line) {
  std::string text = sawtooth_text();
  const std::size_t at = text.find("\n" + key + " ");
  if (at != std::string::npos) {
    const std::size_t end = text.find('\n', at + 1);
    text.replace(at + 1, end - at - 1, line);
  } else {
    const std::size_t m = text.find("\n[mission]") + 1;
    text.insert(text.find('\n', m) + 1, line + "\n");
  }
  const fs::path p = aug::test::scratch_path("aug_test_mission_" + key + ".toml");
  std::ofstream(p) << text;
  return p;
}

void check_refused(const std::string& key, const std::string& line, const std::string& message) {
  const fs::path p = sawtooth_with(key, line);
  INFO(line);
  try {
    read_scenario_file(p);
    FAIL("accepted: " << line);
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find(message) != std::string::npos);
  }
  fs::remove(p);
}

void check_sawtooth(aug::sim::Integrator integrator, const std::string& name) {
  auto sc = read_scenario_file(kScenarios / "sawtooth.toml");
  sc.integrator = integrator;
  const std::size_t yos = aug::test::kSanitized ? 1 : 5;  // support/sanitizer.hpp
  sc.mission.yos = static_cast<long>(yos);
  double z_max = 0, z_min = 1e9;
  const auto out = aug::apps::run_scenario(sc, name, [&](const aug::sim::TraceRow& r) {
    if (r.t > 100) {  // after the first dive has left the start depth
      z_max = std::max(z_max, r.x[aug::state::z]);
      z_min = std::min(z_min, r.x[aug::state::z]);
    }
  });
  INFO(name << " " << out.result.reason);
  REQUIRE(out.result.status == RunStatus::ok);
  CHECK(out.mission_complete);
  REQUIRE(out.yos.size() == yos);
  for (const auto& y : out.yos) {
    INFO("yo " << y.yo);
    CHECK(y.complete == 1);
    // Each leg's glide angle within 0.5 deg of its reference after the 60 s transient.
    CHECK(y.xi_error_dive_max < 0.5);
    CHECK(y.xi_error_climb_max < 0.5);
    // The overshoot at each inflection is reported, and small against the 45 m band.
    CHECK(std::isfinite(y.overshoot_bottom));
    CHECK(y.overshoot_bottom > 0);
    CHECK(y.overshoot_bottom < 2);
    if (y.yo > 1) {
      CHECK(y.overshoot_top > 0);
      CHECK(y.overshoot_top < 2);
    }
    CHECK(y.distance_ground > 150);
    CHECK(y.E_total == Approx(y.E_pump + y.E_drive + y.E_hotel));
    CHECK(y.E_pump > 0);
    CHECK(y.E_drive > 0);
  }
  double overshoot_bottom_max = 0;
  for (const auto& y : out.yos)
    overshoot_bottom_max = std::max(overshoot_bottom_max, y.overshoot_bottom);
  CHECK(z_max == Approx(50 + overshoot_bottom_max).margin(0.05));
  CHECK(z_min <= 1.0);  // the surfacing ends at surface_depth
  CHECK(z_min > 0.9);
  // metrics.csv describes the whole mission: the worst leg, the sums over the yos (the last yo
  // alone, which climbs on to the surface, is a fifth of the distance).
  const aug::sim::Metrics& m = out.metrics;
  double xi_max = 0, overshoot = 0, distance = 0, energy = 0;
  for (const auto& y : out.yos) {
    xi_max = std::max({xi_max, y.xi_error_dive_max, y.xi_error_climb_max});
    overshoot = std::max(overshoot, y.overshoot_bottom);
    if (std::isfinite(y.overshoot_top)) overshoot = std::max(overshoot, y.overshoot_top);
    distance += y.distance_ground;
    energy += y.E_total;
  }
  CHECK(m.yos_complete == static_cast<long>(yos));
  CHECK(m.leg_xi_error_max == Approx(xi_max));
  CHECK(m.leg_xi_error_max < 0.5);
  CHECK(m.overshoot_max == Approx(overshoot));
  CHECK(m.distance_ground == Approx(distance));
  CHECK(m.distance_ground > static_cast<double>(yos - 1) * out.yos.back().distance_ground);
  CHECK(m.E_total == Approx(energy));
  CHECK(m.energy_per_km == Approx(energy / (distance / 1000)));
  CHECK(m.leg_xi_settling_max < 60);  // every leg settles within the 60 s transient
  CHECK(std::isnan(m.theta_sse));     // the single-manoeuvre metrics do not apply
  CHECK(std::isnan(m.theta_settling_time));
  // The pump's bill is the hydraulic work of the swaps (0.095 kg pumped out at 50 m: 93 J at
  // eta 0.5), not the ideal actuators' chattering (the first meter: ~465 J a yo, mostly valve).
  for (std::size_t i = 1; i + 1 < out.yos.size(); ++i) {
    CHECK(out.yos[i].E_pump > 85);
    CHECK(out.yos[i].E_pump < 110);
  }
}
}  // namespace

// One test per controller and integrator: ctest runs them side by side (the CVODE ones are the
// longest of the suite).
TEST_CASE("the 5-yo sawtooth completes with STW (RK4)", "[apps][mission]") {
  check_sawtooth(aug::sim::Integrator::rk4, "stw");
}

TEST_CASE("the 5-yo sawtooth completes with VGSTW (RK4)", "[apps][mission]") {
  check_sawtooth(aug::sim::Integrator::rk4, "vgstw");
}

TEST_CASE("the 5-yo sawtooth completes with STW (CVODE)", "[apps][mission][cvode]") {
  check_sawtooth(aug::sim::Integrator::cvode, "stw");
}

TEST_CASE("the 5-yo sawtooth completes with VGSTW (CVODE)", "[apps][mission][cvode]") {
  check_sawtooth(aug::sim::Integrator::cvode, "vgstw");
}

TEST_CASE("the mission's legs switch on the true depth, at the band's edges", "[apps][mission]") {
  auto sc = read_scenario_file(kScenarios / "sawtooth.toml");
  sc.mission.yos = 2;
  sc.mission.surface = false;
  double last_leg = 0, z_at_switch[4] = {0, 0, 0, 0};
  int switches = 0;
  const auto out = aug::apps::run_scenario(sc, "stw", [&](const aug::sim::TraceRow& r) {
    if (r.leg != last_leg && switches < 4) z_at_switch[switches++] = r.x[aug::state::z];
    last_leg = r.leg;
  });
  REQUIRE(out.result.status == RunStatus::ok);
  CHECK(out.mission_complete);
  CHECK(out.yos.size() == 2);
  REQUIRE(switches == 3);  // dive -> climb -> dive -> climb, then the end at z_climb
  CHECK(z_at_switch[0] == Approx(50).margin(0.01));
  CHECK(z_at_switch[1] == Approx(5).margin(0.01));
  CHECK(z_at_switch[2] == Approx(50).margin(0.01));
}

TEST_CASE("bad [mission] input is refused naming the key", "[apps][mission]") {
  check_refused("z_climb", "z_climb = 50.0", "key 'mission.z_climb'");
  check_refused("z_climb", "z_climb = 60.0", "must be shallower than z_dive");
  check_refused("yos", "yos = 0", "key 'mission.yos'");
  check_refused("yos", "yos = 2.5", "key 'mission.yos'");
  check_refused("dive_glide_angle", "dive_glide_angle = 10.0", "key 'mission.dive_glide_angle'");
  check_refused("climb_glide_angle", "climb_glide_angle = 3.0", "key 'mission.climb_glide_angle'");
  // An infeasible leg trim: beyond the moving-mass rail.
  check_refused("dive_glide_angle", "dive_glide_angle = -80.0", "infeasible leg trim");
  // A band the glider cannot reach: beyond the sea floor, or through the surface.
  check_refused("sea_floor", "sea_floor = 40.0", "key 'mission.z_dive'");
  check_refused("z_climb", "z_climb = 0.5", "deeper than surface_depth");
  check_refused("depth", "depth = 60.0", "key 'mission.z_dive'");  // starts below the band
  check_refused("bogus", "bogus = 1", "key 'mission.bogus'");
}

TEST_CASE("bad [energy] input is refused naming the key", "[apps][mission][energy]") {
  check_refused("deadband", "deadband = -1.0", "key 'energy.deadband'");
  check_refused("valve_rate", "valve_rate = 0.0", "key 'energy.valve_rate'");
  check_refused("pump_efficiency", "pump_efficiency = 1.5", "key 'energy.pump_efficiency'");
  check_refused("hotel_power", "hotel_power = -0.5", "key 'energy.hotel_power'");
}

namespace {
/// The sawtooth with `ocean` inserted before [envelope] (an [ocean] section of the test's).
fs::path sawtooth_with_ocean(const std::string& ocean) {
  std::string text = sawtooth_text();
  text.insert(text.find("[envelope]"), ocean + "\n");
  const fs::path p = aug::test::scratch_path("aug_test_mission_ocean.toml");
  std::ofstream(p) << text;
  return p;
}
std::string refusal(const std::string& ocean) {
  const fs::path p = sawtooth_with_ocean(ocean);
  std::string what;
  try {
    read_scenario_file(p);
  } catch (const ScenarioError& e) {
    what = e.what();
  }
  fs::remove(p);
  return what;
}
}  // namespace

TEST_CASE("[ocean.current] and [ocean.waves] are read and checked", "[apps][ocean][current]") {
  {
    const fs::path p = sawtooth_with_ocean(
        "[ocean.current]\n[[ocean.current.profile]]\ndepth = 0.0\nu = 0.2\n"
        "[[ocean.current.profile]]\ndepth = 50.0\nu = -0.1\n"
        "[ocean.waves]\namplitude = 0.5\nperiod = 7.0\nseed = 4\n");
    const auto sc = read_scenario_file(p);
    fs::remove(p);
    REQUIRE(sc.loop.ocean.current.table.size() == 2);
    CHECK(sc.loop.ocean.current.at(25) == Approx(0.05));
    CHECK(sc.loop.ocean.waves.amplitude == 0.5);
    CHECK(sc.loop.ocean.waves.period == 7.0);
    CHECK(sc.loop.ocean.waves.phase == aug::sim::seeded_phase(4));
    CHECK(sc.loop.ocean.moving());
  }
  {
    const fs::path p = sawtooth_with_ocean("[ocean.current]\nu = -0.3\n");
    const auto sc = read_scenario_file(p);
    fs::remove(p);
    CHECK(sc.loop.ocean.current.at(123) == -0.3);
  }
  CHECK(refusal("[ocean.current]\nu = 5.0\n").find("key 'ocean.current.u'") != std::string::npos);
  CHECK(refusal("[ocean.current]\n").find("key 'ocean.current.u'") != std::string::npos);
  CHECK(refusal("[ocean.current]\n[[ocean.current.profile]]\ndepth = 0.0\nu = 0.2\n")
            .find("at least 2 points") != std::string::npos);
  CHECK(refusal("[ocean.current]\nu = 0.1\n[[ocean.current.profile]]\ndepth = 0.0\nu = 0.2\n")
            .find("not both") != std::string::npos);
  CHECK(refusal("[ocean.current]\n[[ocean.current.profile]]\ndepth = 10.0\nu = 0.2\n"
                "[[ocean.current.profile]]\ndepth = 5.0\nu = 0.1\n")
            .find("must increase") != std::string::npos);
  CHECK(refusal("[ocean.waves]\namplitude = -1.0\n").find("key 'ocean.waves.amplitude'") !=
        std::string::npos);
  CHECK(
      refusal("[ocean.waves]\namplitude = 1.0\nperiod = 0.2\n").find("key 'ocean.waves.period'") !=
      std::string::npos);
}

TEST_CASE("the sheared-current sawtooth: drift over ground, glide through the water",
          "[apps][mission][current]") {
  auto still = read_scenario_file(kScenarios / "sawtooth.toml");
  auto shear = read_scenario_file(kScenarios / "sawtooth_shear.toml");
  if (aug::test::kSanitized) still.mission.yos = shear.mission.yos = 1;  // support/sanitizer.hpp
  const auto a = aug::apps::run_scenario(still, "vgstw", [](const aug::sim::TraceRow&) {});
  const auto b = aug::apps::run_scenario(shear, "vgstw", [](const aug::sim::TraceRow&) {});
  REQUIRE(a.mission_complete);
  REQUIRE(b.mission_complete);
  REQUIRE(a.yos.size() == b.yos.size());
  for (std::size_t i = 0; i < a.yos.size(); ++i) {
    // In still water over ground = through the water; in the shear the drift adds (the current
    // averages +0.05 m/s over the band's depths), the distance through the water barely changes.
    CHECK(a.yos[i].distance_water == Approx(a.yos[i].distance_ground));
    CHECK(b.yos[i].distance_ground > b.yos[i].distance_water + 10);
    CHECK(b.yos[i].distance_water == Approx(a.yos[i].distance_water).epsilon(0.02));
    CHECK(b.yos[i].xi_error_dive_max < 1.0);
    CHECK(b.yos[i].xi_error_climb_max < 1.0);
  }
}

namespace {
fs::path density_with_guidance_line(const std::string& line) {
  std::ifstream in(kScenarios / "sawtooth_density.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t g = text.find("\n[guidance]");
  text.insert(text.find('\n', g + 1) + 1, line + "\n");
  const fs::path p =
      fs::temp_directory_path() / (std::to_string(::getpid()) + "_aug_test_mission_guided.toml");
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST_CASE("guidance on a mission: each leg's depth rate held through a thermocline",
          "[apps][mission][guidance]") {
  auto sc = read_scenario_file(kScenarios / "sawtooth_density.toml");
  REQUIRE(sc.guided);
  const long yos = sc.mission.yos;
  if (aug::test::kSanitized) sc.mission.yos = 2;  // support/sanitizer.hpp
  for (const char* name : {"stw", "vgstw"}) {
    double leg = -1, t_leg = 0, worst = 0, command[2] = {0, 0};
    const auto out = aug::apps::run_scenario(sc, name, [&](const aug::sim::TraceRow& r) {
      if (r.leg != leg) {
        leg = r.leg;
        t_leg = r.t;
      }
      if (r.leg < 2) command[int(r.leg)] = r.z_dot_ref;
      if (r.t - t_leg >= sc.mission.transient)
        worst = std::max(worst, std::abs(r.z_dot - r.z_dot_ref));
    });
    INFO(name << " " << out.result.reason);
    REQUIRE(out.result.status == RunStatus::ok);
    CHECK(out.mission_complete);
    CHECK(out.yos.size() == static_cast<std::size_t>(sc.mission.yos));
    CHECK(yos == 5);
    // The command is each leg's trim depth rate, V sin|xi| = 0.3 sin(25 deg), down then up.
    CHECK(command[0] == Approx(0.1268).epsilon(1e-3));
    CHECK(command[1] == Approx(-0.1268).epsilon(1e-3));
    // After each inflection's transient, within the 1 cm/s depth-rate target (the thermocline's
    // buoyancy ramp, 0.6 g/s at the dive's depth rate, lags the PI by ~0.8 cm/s).
    CHECK(worst < 0.01);
    CHECK(out.metrics.leg_depth_rate_error < 0.005);
    CHECK(out.metrics.leg_xi_error_max < 0.5);
  }
  // Without the guidance the first dive stalls in the denser water below 25 m (+75 g of
  // buoyancy against 47 g of net weight) and never reaches z_dive.
  sc.guided = false;
  const auto stalled = aug::apps::run_scenario(sc, "stw", [](const aug::sim::TraceRow&) {});
  CHECK_FALSE(stalled.mission_complete);
  REQUIRE(stalled.yos.size() == 1);
  CHECK(stalled.yos[0].complete == 0);
  CHECK(stalled.metrics.yos_complete == 0);
  // A vertical_speed has no place in a mission: each leg holds its own trim's depth rate.
  const fs::path p = density_with_guidance_line("vertical_speed = 0.1");
  try {
    read_scenario_file(p);
    FAIL("accepted vertical_speed with [mission]");
  } catch (const ScenarioError& e) {
    CHECK(std::string(e.what()).find("key 'guidance.vertical_speed'") != std::string::npos);
  }
  fs::remove(p);
}

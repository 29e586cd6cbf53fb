// SPDX-License-Identifier: MIT
// The cascade's outer laws for the autopilot's cycle (docs/autopilot-rate.md), read from a file
// and flown on the nonlinear plant: the LQI designed for the outer sample time settles the
// -25 -> +25 deg manoeuvre at 0.25, 1 and 4 s, where the sampled super-twisting loop with the
// 4 Hz files' gains does not at 1 and 4 s; Slocum-like servo drives at a 4 s cycle; the outer
// law's keys are checked and named.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "../../apps/scenario_file.hpp"
#include "edited_scenario.hpp"
#include "run_scenario.hpp"

namespace {
namespace fs = std::filesystem;
const fs::path kFile = fs::path(AUG_SOURCE_DIR) / "data" / "scenarios" / "autopilot_cycle.toml";
constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// The run, and the mass travel per minute over its last 60 s [m/min].
aug::sim::RunOutcome fly(aug::sim::Scenario sc, const std::string& name, double T,
                         double* late_travel = nullptr) {
  sc.outer_sample_time = T;  // every cascade's, as aug_sim --outer-sample-time
  for (auto& c : sc.cascades)
    c.outer_sample_time = 0;
  double travel = 0, last = std::nan("");
  const double from = sc.loop.duration - 60;
  const auto out = aug::apps::run_scenario(sc, name, [&](const aug::sim::TraceRow& r) {
    if (r.t >= from && std::isfinite(last)) travel += std::abs(r.x[aug::state::r_p1] - last);
    last = r.x[aug::state::r_p1];
  });
  if (late_travel) *late_travel = travel;
  return out;
}

/// The reader's error for the shipped file with `from` replaced by `to` ("" when it reads).
std::string error_with(const std::string& from, const std::string& to) {
  return aug::test::error_with(kFile, from, to);
}
}  // namespace

TEST_CASE("autopilot cycle: the LQI designed for T settles at 0.25, 1 and 4 s",
          "[apps][autopilot]") {
  const aug::sim::Scenario sc = aug::apps::read_scenario_file(kFile);
  const struct { double T, settle; } cases[] = {{0.25, 9.0}, {1.0, 11.0}, {4.0, 21.0}};
  for (const auto& c : cases) {
    INFO("T = " << c.T << " s");
    double late_travel = 0;
    const auto out = fly(sc, "lqi", c.T, &late_travel);
    CHECK(out.result.status == aug::sim::RunStatus::ok);
    CHECK(out.metrics.theta_settling_time <= c.settle);
    CHECK(out.metrics.theta_sse <= 1e-3 * kDeg);
    // Over the last 60 s, every sample: 0.146 / 0.123 / 0.124 mm/min, the floor of the inner
    // (1 kHz super-twisting mass) loop, as with every loop at 1 ms; the outer law adds
    // 0.05 / 0.004 / 0.006 mm/min (10 Hz samples).
    CHECK(late_travel <= 0.2e-3);  // [m/min]
  }
}

TEST_CASE("autopilot cycle: the discrete super-twisting law designed for T settles too",
          "[apps][autopilot]") {
  const aug::sim::Scenario sc = aug::apps::read_scenario_file(kFile);
  const struct { double T, settle; } cases[] = {{0.25, 9.0}, {1.0, 11.0}, {4.0, 21.0}};
  for (const auto& c : cases) {
    INFO("T = " << c.T << " s");
    const auto out = fly(sc, "sliding", c.T);
    CHECK(out.result.status != aug::sim::RunStatus::envelope);
    CHECK(out.metrics.theta_settling_time <= c.settle);
    CHECK(out.metrics.theta_sse <= 1e-3 * kDeg);
  }
  // With k1 = k2 = 0 the sliding law is the LQI, command for command: the same metrics.
  aug::sim::Scenario zero = sc;
  for (auto& spec : zero.cascades)
    spec.outer_design.k1 = spec.outer_design.k2 = 0;
  const auto a = fly(zero, "sliding", 1.0), b = fly(sc, "lqi", 1.0);
  CHECK(a.metrics.theta_settling_time == b.metrics.theta_settling_time);
  CHECK(a.metrics.theta_sse == b.metrics.theta_sse);
}

TEST_CASE("autopilot cycle: the 4 Hz super-twisting gains do not settle at 1 s",
          "[apps][autopilot]") {
  // What the LQI above is measured against: the same cascade with the sliding outer loop.
  const aug::sim::Scenario sc = aug::apps::read_scenario_file(kFile);
  const auto out = fly(sc, "stw", 1.0);
  CHECK(out.metrics.theta_sse > 1.0 * kDeg);
  CHECK(out.result.status != aug::sim::RunStatus::ok);  // flagged, not a plain ok
}

TEST_CASE("autopilot cycle: Slocum-like servo drives at a 4 s cycle", "[apps][autopilot]") {
  // slocum_manoeuvre.toml: 2.54 mm/s battery over +-25 mm with a 1 mm deadband, on/off pump.
  // The LQI designed for the cycle sends its command to the drive as its setpoint and keeps it
  // within reach: measured 52.98 s, 0.0025 deg, 0.89 mm/min after settling.
  const aug::sim::Scenario sc = aug::apps::read_scenario_file(
      fs::path(AUG_SOURCE_DIR) / "data" / "scenarios" / "slocum_manoeuvre.toml");
  const auto lqi = fly(sc, "lqi", 4.0);
  CHECK(lqi.result.status == aug::sim::RunStatus::ok);
  CHECK(lqi.metrics.theta_settling_time <= 55.0);
  CHECK(lqi.metrics.theta_sse <= 0.02 * kDeg);
  CHECK(lqi.metrics.mass_settled_travel_rate <= 1e-3);  // [m/min]
  // The sliding outer loop made for 1 ms, sampled every 4 s: 15 deg off, flagged.
  const auto stw = fly(sc, "stw", 4.0);
  CHECK(stw.metrics.theta_sse > 5.0 * kDeg);
  CHECK(stw.result.status != aug::sim::RunStatus::ok);
}

TEST_CASE("autopilot cycle: a run that ends off its target pitch is not a plain ok",
          "[apps][autopilot]") {
  // The pilot law with a Slocum's gains ends ~0.65 deg off on Graver's hull at T = 1 s.
  aug::sim::Scenario sc = aug::apps::read_scenario_file(kFile);
  const auto off = fly(sc, "pilot", 1.0);
  CHECK(off.metrics.theta_sse > 0.1 * kDeg);
  CHECK(off.result.status == aug::sim::RunStatus::off_target);
  CHECK_THAT(std::string(off.result.reason), Catch::Contains("pitch_tolerance_deg = 0.1"));
  sc.pitch_tolerance = 2 * kDeg;  // a looser spec: the same run is within it
  CHECK(fly(sc, "pilot", 1.0).result.status == aug::sim::RunStatus::ok);
  sc.loop.duration = 5;  // cut before the 2 % band is reached: never settled
  const auto cut = fly(sc, "lqi", 1.0);
  CHECK(cut.result.status == aug::sim::RunStatus::off_target);
  CHECK_THAT(std::string(cut.result.reason), Catch::Contains("never settled"));
  // The key is read and checked.
  CHECK(error_with("duration = 120.0", "duration = 120.0\npitch_tolerance_deg = 0.5").empty());
  CHECK_THAT(error_with("duration = 120.0", "duration = 120.0\npitch_tolerance_deg = 0"),
             Catch::Contains("pitch_tolerance_deg"));
  CHECK_THAT(error_with("duration = 120.0", "duration = 120.0\npitch_tolerance_deg = 90"),
             Catch::Contains("pitch_tolerance_deg"));
}

TEST_CASE("autopilot cycle: outer_law and its tables are checked, naming the key",
          "[apps][autopilot]") {
  CHECK(error_with("", "").empty());
  CHECK_THAT(error_with("outer_law = \"lqi\"", "outer_law = \"pid\""),
             Catch::Contains("key 'cascade.lqi.outer_law'") && Catch::Contains("super_twisting"));
  CHECK_THAT(error_with("q_integral = 1e3", "q_integral = -1"),
             Catch::Contains("key 'cascade.lqi.lqi.q_integral'"));
  CHECK_THAT(error_with("r = 1e2", "r = 1e2\nq_tehta = 3"),
             Catch::Contains("cascade.lqi.lqi.q_tehta"));
  CHECK_THAT(error_with("deadband = 0.00127", "deadband = 0.5"),
             Catch::Contains("cascade.pilot.pilot.deadband"));
  // An [outer] table beside another outer law is not read: refused, not ignored.
  CHECK_THAT(
      error_with("[cascade.pilot.inner]", "[cascade.pilot.outer]\nk1 = 1\n[cascade.pilot.inner]"),
      Catch::Contains("cascade.pilot.outer"));
  // The LQI is a sampled law: a continuous run is refused when it starts.
  aug::sim::Scenario sc = aug::apps::read_scenario_file(kFile);
  sc.loop.mode = aug::sim::Mode::continuous;
  CHECK_THROWS_WITH(fly(sc, "lqi", 1.0), Catch::Contains("sampled law"));
}

TEST_CASE("autopilot cycle: the buoyancy law and the holding key are checked, naming the key",
          "[apps][autopilot]") {
  const std::string gains =
      "[cascade.lqi.buoyancy]\ndiscretisation = \"implicit\"\nk1 = 0.85\nk2 = 0.35";
  CHECK(error_with(gains, "[cascade.lqi.buoyancy]\nlaw = \"volume\"").empty());
  CHECK(error_with(gains, "[cascade.lqi.buoyancy]\nlaw = \"volume\"\nhysteresis = 0.004").empty());
  // The volume law has no gains: they are unknown keys, not ignored.
  CHECK_THAT(error_with(gains, "[cascade.lqi.buoyancy]\nlaw = \"volume\"\nk1 = 0.85"),
             Catch::Contains("cascade.lqi.buoyancy.k1") && Catch::Contains("unknown key"));
  CHECK_THAT(error_with(gains, "[cascade.lqi.buoyancy]\nlaw = \"volume\"\nhysteresis = -1"),
             Catch::Contains("cascade.lqi.buoyancy.hysteresis"));
  CHECK_THAT(error_with(gains, "[cascade.lqi.buoyancy]\nlaw = \"pump\""),
             Catch::Contains("cascade.lqi.buoyancy.law") && Catch::Contains("volume"));
  CHECK(error_with("r = 1e2", "r = 1e2\nholding = false").empty());
  CHECK_THAT(error_with("r = 1e2", "r = 1e2\nholding = 3"),
             Catch::Contains("cascade.lqi.lqi.holding"));
}

TEST_CASE("autopilot cycle: a k_xi past the cascade's minimum-phase edge is refused at the start",
          "[apps][autopilot]") {
  aug::sim::Scenario sc = aug::apps::read_scenario_file(kFile);
  for (auto& c : sc.cascades)
    if (c.name == "stw") c.params.k_xi = 40;  // the edge is ~35.4 on the dive, ~36.4 on the climb
  CHECK_THROWS_WITH(fly(sc, "stw", 0.001), Catch::Contains("cascade.stw.k_xi") &&
                                               Catch::Contains("right half-plane") &&
                                               Catch::Contains("limit 35."));
}

TEST_CASE("margin warning: a loop near its actuator's limit while in spec ends low_margin",
          "[apps][autopilot]") {
  // The paper's disturbance enters the inner loop: |u_eq + z| / w1_max ~ 0.50 at its amplitude,
  // 0.87-0.89 at 1.75x (STW still within 0.06 deg: in spec, warned).
  aug::sim::Scenario sc = aug::apps::read_scenario_file(fs::path(AUG_SOURCE_DIR) / "data" /
                                                        "scenarios" / "disturbance.toml");
  const auto nominal = aug::apps::run_scenario(sc, "stw", [](const aug::sim::TraceRow&) {});
  CHECK(nominal.result.status == aug::sim::RunStatus::ok);
  CHECK(nominal.metrics.margin_peak == Approx(0.50).margin(0.02));
  sc.loop.disturbance.a1 *= 1.75;
  sc.loop.disturbance.a2 *= 1.75;
  const auto near = aug::apps::run_scenario(sc, "stw", [](const aug::sim::TraceRow&) {});
  CHECK(near.metrics.theta_sse < sc.pitch_tolerance);
  CHECK(near.metrics.margin_peak > aug::sim::kMarginWarning);
  CHECK(near.result.status == aug::sim::RunStatus::low_margin);
  CHECK_THAT(std::string(near.result.reason), Catch::Contains("low margin"));
}

TEST_CASE("the EKF with servo drives is refused, naming the key", "[apps][autopilot]") {
  std::ifstream in(fs::path(AUG_SOURCE_DIR) / "data" / "scenarios" / "slocum_manoeuvre.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text += "\n[sensors]\nestimator = \"ekf\"\n";
  const fs::path p = aug::test::scratch_path("autopilot") / "slocum_ekf.toml";
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
  try {
    (void)aug::apps::read_scenario_file(p);
    FAIL("accepted");
  } catch (const aug::apps::ScenarioError& e) {
    CHECK_THAT(std::string(e.what()),
               Catch::Contains("sensors.estimator") && Catch::Contains("servo drives"));
  }
}

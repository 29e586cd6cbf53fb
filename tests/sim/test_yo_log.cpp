// SPDX-License-Identifier: MIT
// A mission's whole-run metrics (aug/mission/yo_log.hpp YoLog::apply_to, metrics.hpp): the worst
// leg, the sums over every yo, never the last leg's alone; the single-manoeuvre metrics become NaN.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "aug/mission/yo_log.hpp"
#include "aug/record/metrics.hpp"

namespace {
namespace state = aug::state;
using aug::sim::Leg;
using aug::sim::TraceRow;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// One leg of a synthetic mission, 1 s rows: the glide-angle error is `e_big` [deg] until
/// `settle` s after the switch, then `e_small`; z runs linearly from z0 to z1 (peak: `z_peak`
/// at the first row); x advances 0.25 m/s.
struct LegSpec {
  Leg leg;
  int yo;
  double duration, settle, e_big, e_small, z0, z1, z_dot_error;
};

std::vector<TraceRow> mission_rows(const std::vector<LegSpec>& legs) {
  std::vector<TraceRow> rows;
  double t = 0;
  for (const LegSpec& l : legs) {
    const double xi_target = l.leg == Leg::dive ? -25 * kDeg : 25 * kDeg;
    for (int k = 0; k < int(l.duration); ++k, t += 1) {
      TraceRow r;
      r.t = t;
      r.leg = double(int(l.leg));
      r.yo = l.yo;
      r.xi_target = xi_target;
      r.xi = xi_target + (k < l.settle ? l.e_big : l.e_small) * kDeg;
      r.x[state::x] = 0.25 * t;
      r.x[state::z] = l.z0 + (l.z1 - l.z0) * k / l.duration;
      r.z_dot_ref = 0.1;
      r.z_dot = 0.1 + l.z_dot_error;
      r.E_hotel = 0.5 * t;  // running totals, as run.hpp sets them
      r.E_pump = 0.1 * t;
      rows.push_back(r);
    }
  }
  return rows;
}
}  // namespace

TEST_CASE("mission metrics: the worst leg and the sums over every yo, not the last leg's",
          "[sim][mission][metrics]") {
  aug::sim::MissionSpec m;
  m.active = true;
  m.z_dive = 50;
  m.z_climb = 5;
  m.yos = 2;
  m.transient = 10;
  // Yo 1: a slow first dive (settles 40 s after its start, 10 deg off until then) and a climb
  // that sinks 1.5 m below z_dive; yo 2 flies well, its last leg best of all.
  const auto rows = mission_rows({
      {Leg::dive, 1, 200, 40, 10.0, 0.15, 5.0, 50.0, 0.02},
      {Leg::climb, 1, 200, 5, 3.0, 0.08, 51.5, 5.0, 0.00},
      {Leg::dive, 2, 200, 5, 3.0, 0.06, 4.5, 50.0, 0.00},
      {Leg::climb, 2, 200, 5, 3.0, 0.05, 50.2, 5.0, 0.00},
  });
  aug::sim::YoLog log(m);
  auto acc = aug::sim::MetricsAccumulator::for_run(1.0, rows.back().t);
  for (const auto& r : rows) {
    log.add(r);
    acc.add(r);
  }
  log.finish(true);
  aug::sim::Metrics metrics = acc.result(true);
  REQUIRE(std::isfinite(metrics.theta_sse));  // a single-manoeuvre metric, before the mission's
  log.apply_to(metrics);
  const auto& yos = log.yos();
  REQUIRE(yos.size() == 2);
  // The worst leg is the first: 10 deg from the end of its 10 s transient until it settles.
  CHECK(metrics.leg_xi_error_max == Approx(10.0));
  CHECK(yos[1].xi_error_climb_max == Approx(0.05));  // the last leg's (what it must not be)
  // Mean over every leg's rows after its transient (190 rows each): yo 1's dive has 30 at 10 deg.
  const double mean = (30 * 10.0 + 160 * 0.15 + 190 * (0.08 + 0.06 + 0.05)) / (4 * 190.0);
  CHECK(metrics.leg_xi_error_mean == Approx(mean));
  // Settling after each switch (bands: 2 % of the first error, >= 0.1 deg): 40 s for the first
  // leg, 5 s for the others.
  CHECK(metrics.leg_xi_settling_max == Approx(40.0));
  // The worst overshoot: yo 1's bottom (1.5 m), not yo 2's (0.2 m bottom, 0.5 m top).
  CHECK(metrics.overshoot_max == Approx(1.5));
  CHECK(yos[1].overshoot_bottom == Approx(0.2));
  CHECK(metrics.yos_complete == 2);
  // Depth-rate error after the transients: only yo 1's dive is 2 cm/s off.
  CHECK(metrics.leg_depth_rate_error == Approx(0.02 * 190 / (4 * 190.0)));
  // The whole run's distance and energy are the sums of the yos'.
  CHECK(metrics.distance_ground == Approx(yos[0].distance_ground + yos[1].distance_ground));
  CHECK(metrics.distance_ground == Approx(0.25 * 799));
  CHECK(metrics.E_total == Approx(yos[0].E_total + yos[1].E_total));
  CHECK(metrics.energy_per_km == Approx(metrics.E_total / (0.25 * 799 / 1000)));
  // The single-manoeuvre metrics do not apply to a mission.
  CHECK(std::isnan(metrics.theta_sse));
  CHECK(std::isnan(metrics.theta_settling_time));
  CHECK(std::isnan(metrics.s1_band));
  CHECK(std::isnan(metrics.speed_mean));
  CHECK(std::isnan(metrics.xi_settling_time));
}

TEST_CASE("mission metrics: a leg that ends outside its band never settled",
          "[sim][mission][metrics]") {
  aug::sim::MissionSpec m;
  m.active = true;
  m.yos = 1;
  m.transient = 10;
  const auto rows = mission_rows({
      {Leg::dive, 1, 100, 5, 3.0, 0.05, 5.0, 50.0, 0.0},
      {Leg::climb, 1, 100, 1000, 3.0, 3.0, 50.1, 5.0, 0.0},  // 3 deg off to the end
  });
  aug::sim::YoLog log(m);
  for (const auto& r : rows)
    log.add(r);
  log.finish(true);
  aug::sim::Metrics metrics;
  log.apply_to(metrics);
  CHECK(std::isnan(metrics.leg_xi_settling_max));
  CHECK(metrics.leg_xi_error_max == Approx(3.0));
}

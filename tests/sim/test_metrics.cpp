// SPDX-License-Identifier: MIT
#include "aug/record/metrics.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using aug::sim::compute_metrics;
using aug::sim::Metrics;
using aug::sim::TraceRow;
namespace state = aug::state;

constexpr double kDt = 1e-3;

// theta(t) = 1 - e^{-t} towards theta_ref = 1, m_em(t) = 0.5 e^{-t/2} towards m_em_ref = 0,
// t = 0 .. 20 s every millisecond. w1 alternates +-1 (total variation 2 per sample), u_b is the
// ramp 0.01 t (total variation 0.2), s1 = 5 before the pitch settles and 0.3 sin(t) after,
// s2 = -2 before and -0.04 cos(t) after.
std::vector<TraceRow> exponential_trace() {
  std::vector<TraceRow> tr;
  const double t_settle = std::log(50.0);  // e^{-t} = 0.02
  for (int k = 0; k <= 20000; ++k) {
    TraceRow r;
    r.t = k / 1000.0;
    r.x[state::theta] = 1.0 - std::exp(-r.t);
    r.theta_ref = 1.0;
    r.theta_target = 1.0;
    r.m_em = 0.5 * std::exp(-r.t / 2);
    r.m_em_ref = 0.0;
    r.w1 = (k % 2 == 0) ? 1.0 : -1.0;
    r.u_b = 0.01 * r.t;
    const bool settled = r.t >= t_settle;
    r.s1 = settled ? 0.3 * std::sin(r.t) : 5.0;
    r.s2 = settled ? -0.04 * std::cos(r.t) : -2.0;
    tr.push_back(r);
  }
  return tr;
}

}  // namespace

TEST_CASE("metrics: known answers on an exponential approach", "[sim][metrics]") {
  const Metrics m = compute_metrics(exponential_trace());
  // 2 % band of a unit step entered for good when e^{-t} <= 0.02, t = ln 50 = 3.912 s; the
  // trace is sampled every ms, so the first sample inside is within one sample after it.
  CHECK(m.theta_settling_time >= std::log(50.0));
  CHECK(m.theta_settling_time <= std::log(50.0) + kDt);
  // m_em: band 0.02 * 0.5, entered when e^{-t/2} <= 0.02, t = 2 ln 50 = 7.824 s.
  CHECK(m.m_em_settling_time >= 2 * std::log(50.0));
  CHECK(m.m_em_settling_time <= 2 * std::log(50.0) + kDt);
  // Mean |error| over the last 10 s (t in [10, 20], 10001 samples): about
  // (e^{-10} - e^{-20}) / 10 for theta; the sample mean differs from it by O(dt) relative.
  const double theta_sse = (std::exp(-10.0) - std::exp(-20.0)) / 10.0;
  CHECK(m.theta_sse == Approx(theta_sse).epsilon(1e-3));
  const double m_em_sse = 0.5 * 2 * (std::exp(-5.0) - std::exp(-10.0)) / 10.0;
  CHECK(m.m_em_sse == Approx(m_em_sse).epsilon(1e-3));
  // Bands: max |s| from the settling time on. s1 = 0.3 sin t reaches 0.3 at t = pi/2 + 2 pi
  // (inside 3.9 .. 20 s); s2 = -0.04 cos t reaches 0.04 at t = pi, 3 pi, 5 pi.
  CHECK(m.s1_band == Approx(0.3).epsilon(1e-6));
  CHECK(m.s2_band == Approx(0.04).epsilon(1e-6));
  // IAE: integral of e^{-t} over 0..20 = 1 - e^{-20}; the trapezoidal rule errs by ~dt^2 / 12.
  CHECK(m.iae_theta == Approx(1.0 - std::exp(-20.0)).epsilon(1e-6));
  // Total variation: 20000 jumps of 2 in w1; the ramp u_b moves 0.2 in all.
  CHECK(m.w1_total_variation == Approx(40000.0).epsilon(1e-12));
  CHECK(m.u_b_total_variation == Approx(0.2).epsilon(1e-9));
}

TEST_CASE("metrics: settling is the last entry into the band", "[sim][metrics]") {
  // Error 1 at t = 0; inside the 2 % band (0.02) on [1, 2), out again at [2, 3), in from 3 s on.
  std::vector<TraceRow> tr;
  for (int k = 0; k <= 500; ++k) {
    TraceRow r;
    r.t = k / 100.0;
    r.theta_ref = 0.0;
    const double e = r.t < 1 ? 1.0 : (r.t < 2 ? 0.01 : (r.t < 3 ? 0.5 : -0.015));
    r.x[state::theta] = e;
    r.s1 = r.t < 3 ? 9.0 : 0.25;
    tr.push_back(r);
  }
  const Metrics m = compute_metrics(tr);
  CHECK(m.theta_settling_time == Approx(3.0).margin(1e-9));
  CHECK(m.s1_band == Approx(0.25));  // the excursion before the final entry does not count
  CHECK(m.theta_sse == Approx(0.015 * 201.0 / 501.0 + 0.5 * 100.0 / 501.0 + 0.01 * 100.0 / 501.0 +
                              1.0 * 100.0 / 501.0)
                           .epsilon(1e-9));  // trace shorter than 10 s: all of it

  // Leaving the band at the end: never settled, no band.
  tr.back().x[state::theta] = 0.3;
  const Metrics never = compute_metrics(tr);
  CHECK(std::isnan(never.theta_settling_time));
  CHECK(std::isnan(never.s1_band));
  CHECK(std::isnan(never.mass_travel_rate));
  // s2 belongs to the buoyancy loop, settled from t = 0 here (no error): its band is measured.
  CHECK(never.s2_band == 0.0);
}

TEST_CASE("metrics: the band is never narrower than the absolute tolerance", "[sim][metrics]") {
  // A 0.5 deg step (2 % = 0.01 deg) with a +-0.05 deg residual oscillation: inside the 0.1 deg
  // floor from 1 s on, so it settles; without the floor it never would.
  constexpr double deg = 3.14159265358979323846 / 180.0;
  std::vector<TraceRow> tr;
  for (int k = 0; k <= 3000; ++k) {
    TraceRow r;
    r.t = k / 100.0;
    r.theta_target = r.theta_ref = 0.5 * deg;
    r.x[state::theta] = r.t < 1 ? 0.0 : 0.5 * deg + 0.05 * deg * std::sin(5 * r.t);
    r.x[state::r_p1] = 0.001 * std::sin(r.t);  // travels 4 mm per 2 pi s
    tr.push_back(r);
  }
  const Metrics m = compute_metrics(tr);
  CHECK(m.theta_settling_time == Approx(1.0).margin(1e-9));
  aug::sim::SettlingTolerance strict;
  strict.theta = 0;
  CHECK(std::isnan(compute_metrics(tr, strict).theta_settling_time));
  // Travel over the steady window (the last 20 s: 10..30 s) per minute: 1 mm x the integral of
  // |cos t| over [10, 30] (18.6682), / 20 s x 60 s.
  CHECK(m.mass_travel_rate == Approx(0.0374038).epsilon(1e-4));
}

TEST_CASE("metrics: a run cut short reports no settling", "[sim][metrics]") {
  aug::sim::MetricsAccumulator acc(100, 1.0);
  for (int k = 0; k <= 100; ++k) {
    TraceRow r;
    r.t = k / 100.0;
    r.theta_target = r.theta_ref = 1.0;
    r.x[state::theta] = 1.0;
    r.alpha = k == 50 ? -0.3 : 0.1;
    acc.add(r);
  }
  CHECK(acc.result(true).theta_settling_time == 0.0);
  CHECK(std::isnan(acc.result(false).theta_settling_time));
  CHECK(std::isnan(acc.result(false).s1_band));
  CHECK(acc.result(false).alpha_peak == 0.3);
}

TEST_CASE("metrics: an empty trace has no numbers", "[sim][metrics]") {
  const Metrics m = compute_metrics({});
  CHECK(std::isnan(m.theta_settling_time));
  CHECK(std::isnan(m.theta_sse));
  CHECK(std::isnan(m.m_em_settling_time));
  CHECK(std::isnan(m.s1_band));
  CHECK(m.iae_theta == 0.0);
  CHECK(m.w1_total_variation == 0.0);
}

TEST_CASE("metrics: glide-angle, speed and depth-rate settling; drives after settling",
          "[sim][metrics][pilot]") {
  std::vector<TraceRow> tr = exponential_trace();
  // xi from 0 to 1 like theta but 1 s later; V from 0.2 to 0.3 m/s as 0.3 - 0.1 e^{-t};
  // z_dot 5 cm/s off its reference until t = 4 s; the mass steps 1 mm at t = 10 s and 12 s
  // (after the pitch settled at 3.9 s); u_b on (> 0) from 10 to 11 s and 15 to 16 s.
  for (auto& r : tr) {
    r.xi = r.t < 1 ? 0.0 : 1.0 - std::exp(-(r.t - 1));
    r.V = 0.3 - 0.1 * std::exp(-r.t);
    r.z_dot = r.t < 4 ? 0.15 : 0.1;
    r.z_dot_ref = 0.1;
    r.x[state::r_p1] = r.t < 10 ? 0.0 : (r.t < 12 ? 0.001 : 0.002);
    r.u_b = (r.t >= 10 && r.t < 11) || (r.t >= 15 && r.t < 16) ? 1e-3 : 0.0;
  }
  aug::sim::MetricsAccumulator acc(tr.size(), tr.back().t);
  acc.set_glide({1.0, 0.3});
  for (const auto& r : tr)
    acc.add(r);
  const Metrics m = acc.result();
  CHECK(m.xi_settling_time == Approx(1 + std::log(50.0)).margin(2 * kDt));
  // speed band max(2 % of 0.1, 5 mm/s) = 5 mm/s: 0.1 e^{-t} <= 0.005 at t = ln 20
  CHECK(m.speed_settling_time == Approx(std::log(20.0)).margin(2 * kDt));
  CHECK(m.depth_rate_settling_time == Approx(4.0).margin(2 * kDt));
  // 2 mm of travel from the pitch settling (3.912 s) to 20 s: per minute
  CHECK(m.mass_settled_travel_rate ==
        Approx(0.002 / (20 - m.theta_settling_time) * 60).epsilon(1e-6));
  // four switches (on, off, on, off) from the m_em settling (7.824 s) to 20 s
  CHECK(m.pump_switch_rate == Approx(4 / (20 - m.m_em_settling_time) * 60).epsilon(1e-6));
  // Without a glide target the glide settling is not measured.
  const Metrics none = compute_metrics(tr);
  CHECK(std::isnan(none.xi_settling_time));
  CHECK(std::isnan(none.speed_settling_time));
}

TEST_CASE("metrics: a mission's accumulator computes only the whole-run metrics",
          "[sim][metrics][mission]") {
  std::vector<TraceRow> tr = exponential_trace();
  for (auto& r : tr) {
    r.x[state::x] = 0.3 * r.t;
    r.x[state::r_p1] = 0.001 * std::sin(r.t);
    r.V = 0.3 - 0.1 * std::exp(-r.t);
    r.alpha = 0.1 * std::sin(r.t);
    r.E_hotel = 0.5 * r.t;
  }
  aug::sim::MetricsAccumulator single(tr.size(), tr.back().t), mission(tr.size(), tr.back().t);
  mission.set_mission();
  for (const auto& r : tr) {
    single.add(r);
    mission.add(r);
  }
  const Metrics s = single.result(), m = mission.result();
  REQUIRE(std::isfinite(s.theta_settling_time));
  REQUIRE(std::isfinite(s.theta_sse));
  for (double Metrics::*f : aug::sim::single_manoeuvre_metrics)
    CHECK(std::isnan(m.*f));
  // Every other column is the same number, to the bit.
  for (const auto& c : aug::sim::Columns<Metrics>::list) {
    const auto& list = aug::sim::single_manoeuvre_metrics;
    if (std::find(list.begin(), list.end(), c.value) != list.end()) continue;
    INFO(c.name);
    CHECK(((std::isnan(s.*c.value) && std::isnan(m.*c.value)) || s.*c.value == m.*c.value));
  }
}

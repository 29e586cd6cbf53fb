// SPDX-License-Identifier: MIT
// A second plant through the same closed loop and recorder: the damped pendulum of
// tests/support/pendulum.hpp, flown by aug::sim::simulate and written by aug::apps::CsvTraceWriter.
// Nothing of the glider is used, so what the sim layer needs from a plant is exactly what that
// header provides.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "../../apps/csv_writer.hpp"
#include "../support/pendulum.hpp"
#include "aug/sim/closed_loop.hpp"
#if AUG_TEST_WITH_CVODE
#include "aug/sim/cvode_plant_integrator.hpp"
#endif

namespace {

// The concepts are checked at compile time: the pendulum and its controller model them; a plant
// without dynamics, or a controller whose update() takes no known disturbance, does not.
struct NoDynamics {
  using State = Eigen::Vector2d;
  using Input = Eigen::Matrix<double, 1, 1>;
  using Reference = pendulum::Reference;
  using Known = pendulum::Known;
  using Row = pendulum::Row;
  void apply_events(double) {}
};
struct NoKnown {
  pendulum::Sample update(const Eigen::Vector2d&, const pendulum::Reference&, double) const;
};
static_assert(aug::sim::is_plant_v<pendulum::Plant>);
static_assert(aug::sim::is_loop_v<pendulum::Controller, pendulum::Plant>);
static_assert(!aug::sim::is_plant_v<NoDynamics>);
static_assert(!aug::sim::is_plant_v<int>);
static_assert(!aug::sim::is_loop_v<NoKnown, pendulum::Plant>);

using aug::sim::LoopOptions;
using aug::sim::Mode;
using aug::sim::RunResult;
using aug::sim::RunStatus;

struct Flight {
  RunResult result;
  std::vector<pendulum::Row> rows;
  std::string csv;
};

/// One run: every row kept in memory and streamed as CSV (thinned by `thin`).
template <class Advance>
Flight fly(const pendulum::Params& p, const pendulum::World& w, const pendulum::State& x0,
           double phi_d, const LoopOptions& o, Advance&& advance, int thin = 1) {
  REQUIRE(o.validate().ok());
  pendulum::Plant plant(p, w);
  pendulum::Controller loop(2.0, p, pendulum::gains());
  std::ostringstream out;
  aug::apps::CsvTraceWriter<pendulum::Row> writer(out, thin);
  Flight f;
  f.result = aug::sim::simulate(plant, loop, x0, pendulum::Reference{phi_d}, o, advance,
                                [&](const pendulum::Row& r) {
                                  f.rows.push_back(r);
                                  writer.add(r);
                                });
  writer.finish();
  f.csv = out.str();
  return f;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    lines.push_back(l);
  return lines;
}

std::vector<double> numbers_of(const std::string& line) {
  std::vector<double> v;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');)
    v.push_back(std::stod(cell));
  return v;
}

bool contains(const char* text, const char* part) {
  return std::strstr(text, part) != nullptr;
}

// The world of the convergence runs: a 0.2 N m sinusoidal torque and the inertia 20 % above the
// controller's model from t = 4 s.
pendulum::World disturbed_world() {
  pendulum::World w;
  w.torque_amplitude = 0.2;
  w.torque_omega = 2.0;
  w.event_time = 4.0;
  w.inertia_factor = 1.2;
  return w;
}

const pendulum::State kHanging(0.0, 0.0);
constexpr double kTarget = 1.0;  ///< [rad]

}  // namespace

TEST_CASE("second plant: a pendulum flies through simulate and the CSV recorder",
          "[sim][second_plant]") {
  LoopOptions o;
  o.duration = 10.0;
  o.sample_time = 1e-3;
  const Flight f = fly(pendulum::Params{}, disturbed_world(), kHanging, kTarget, o,
                       aug::sim::Rk4PlantIntegrator{1});
  REQUIRE(f.result.status == RunStatus::ok);
  CHECK(f.result.reason[0] == '\0');
  CHECK(f.result.samples == 10001);
  CHECK(f.result.t_end == Approx(10.0).margin(1e-12));
  REQUIRE(f.rows.size() == 10001);

  // The CSV is the pendulum's: its header, one line per row, the numbers read back exactly.
  const auto lines = lines_of(f.csv);
  REQUIRE(lines.size() == 1 + 10001);
  CHECK(lines[0] == "t,phi,phi_dot,phi_ref,torque,disturbance,s,z");
  CHECK(lines[0] == aug::apps::csv_header<pendulum::Row>());
  const auto last = numbers_of(lines.back());
  REQUIRE(last.size() == 8);
  const pendulum::Row& r = f.rows.back();
  CHECK(last[0] == r.t);
  CHECK(last[1] == r.phi);
  CHECK(last[2] == r.phi_dot);
  CHECK(last[3] == kTarget);
  CHECK(last[4] == r.torque);
  CHECK(last[5] == r.disturbance);
  CHECK(last[6] == r.s);
  CHECK(last[7] == r.z);
  // The world's disturbance is on the rows: d(t) = 0.2 sin(2 t).
  CHECK(f.rows[1234].disturbance == Approx(0.2 * std::sin(2.0 * 1.234)).margin(1e-15));

  // Converged despite the disturbance and the inertia jump at 4 s: s on the sliding surface,
  // the angle on its reference; the integral z carries the disturbance (z ~ -d/J, scaled).
  double max_e = 0, max_s = 0;
  for (const auto& row : f.rows) {
    if (row.t < 8.0) continue;
    max_e = std::max(max_e, std::abs(row.phi - kTarget));
    max_s = std::max(max_s, std::abs(row.s));
  }
  CHECK(max_e < 1e-4);  // measured 1.9e-5 rad
  CHECK(max_s < 1e-4);  // measured 9.2e-6 rad/s
  // At the start the error was the full step.
  CHECK(std::abs(f.rows.front().phi - kTarget) == Approx(1.0));

  // Thinned: every 100th row plus the last (10000 is a multiple of 100: 101 rows).
  const Flight thin = fly(pendulum::Params{}, disturbed_world(), kHanging, kTarget, o,
                          aug::sim::Rk4PlantIntegrator{1}, 100);
  const auto tl = lines_of(thin.csv);
  REQUIRE(tl.size() == 1 + 101);
  CHECK(numbers_of(tl[2])[0] == Approx(0.1).margin(1e-12));
  CHECK(tl.back() == lines.back());
}

TEST_CASE("second plant: sampled RK4 matches the closed-form solution of the held torque",
          "[sim][second_plant]") {
  // Without gravity the pendulum is a damped rotor, phi_ddot = -b phi_dot + u / J: under a torque
  // held over [t, t + h] the state at t + h is known in closed form. Every sample of the run is
  // checked against it (from the row's state and the row's held torque), so the loop's
  // zero-order hold, its timing and RK4's accuracy are all tested; the local error of RK4 falls
  // as 1/n^4 with n substeps.
  pendulum::Params p;
  p.g_over_l = 0.0;
  pendulum::World w;  // no disturbance, no event
  LoopOptions o;
  o.duration = 3.0;
  o.sample_time = 0.05;
  const double h = o.sample_time, b = p.damping;
  auto exact = [&](const pendulum::Row& r) {
    const double w_inf = r.torque / (p.inertia * b);  // terminal rate under the held torque
    const double decay = std::exp(-b * h);
    return pendulum::State(r.phi + w_inf * h + (r.phi_dot - w_inf) * (1 - decay) / b,
                           w_inf + (r.phi_dot - w_inf) * decay);
  };
  auto max_local_error = [&](int substeps) {
    LoopOptions oo = o;
    oo.rk4_substeps = substeps;
    const Flight f = fly(p, w, kHanging, kTarget, oo, aug::sim::Rk4PlantIntegrator{substeps});
    REQUIRE(f.result.status == RunStatus::ok);
    REQUIRE(f.rows.size() == 61);
    double err = 0;
    for (std::size_t k = 0; k + 1 < f.rows.size(); ++k) {
      CHECK(f.rows[k + 1].t - f.rows[k].t == Approx(h).margin(1e-12));
      const pendulum::State x1(f.rows[k + 1].phi, f.rows[k + 1].phi_dot);
      err = std::max(err, (x1 - exact(f.rows[k])).cwiseAbs().maxCoeff());
    }
    return err;
  };
  const double e1 = max_local_error(1), e2 = max_local_error(2), e4 = max_local_error(4);
  CHECK(e1 < 1e-6);   // measured 1.4e-9, 8.5e-11, 5.3e-12 for 1, 2, 4 substeps
  CHECK(e1 > 1e-12);  // not zero: the comparison sees the integrator
  CHECK(e1 / e2 == Approx(16.0).epsilon(0.15));
  CHECK(e2 / e4 == Approx(16.0).epsilon(0.15));
}

TEST_CASE("second plant: continuous mode integrates the controller's integral with the plant",
          "[sim][second_plant]") {
  LoopOptions o;
  o.duration = 10.0;
  o.sample_time = 1e-3;
  o.mode = Mode::continuous;
  const Flight f = fly(pendulum::Params{}, disturbed_world(), kHanging, kTarget, o,
                       aug::sim::Rk4PlantIntegrator{1});
  REQUIRE(f.result.status == RunStatus::ok);
  REQUIRE(f.rows.size() == 10001);
  double max_e = 0;
  for (const auto& row : f.rows)
    if (row.t >= 8.0) max_e = std::max(max_e, std::abs(row.phi - kTarget));
  CHECK(max_e < 1e-4);
  // z is an ODE state here: it moves from 0 by integrating -k2 sign(s) (|z_dot| <= k2).
  const double k2 = pendulum::gains().k2;
  CHECK(f.rows.front().z == 0.0);
  for (std::size_t k = 1; k < f.rows.size(); ++k)
    REQUIRE(std::abs(f.rows[k].z - f.rows[k - 1].z) <= k2 * o.sample_time * (1 + 1e-9));
}

#if AUG_TEST_WITH_CVODE
TEST_CASE("second plant: CVODE<2> and RK4 plant integrators agree", "[sim][second_plant][cvode]") {
  // The nonlinear pendulum with the disturbance and the inertia event, 5 s sampled at 1 ms.
  // RK4 with 4 substeps (h = 250 us) is accurate to ~1e-14 per sample here; the difference is
  // CVODE's (rtol 1e-10, restarted at each of the 5000 samples), amplified where sign(s) near
  // s = 0 decides differently. Measured: phi 6.4e-8 rad, phi_dot 1.0e-7 rad/s.
  LoopOptions o;
  o.duration = 5.0;
  o.sample_time = 1e-3;
  const Flight a = fly(pendulum::Params{}, disturbed_world(), kHanging, kTarget, o,
                       aug::sim::Rk4PlantIntegrator{4});
  aug::sim::CvodeOptions co;
  co.rtol = 1e-10;
  co.atol = 1e-12;
  aug::sim::CvodePlantIntegrator<2> cvode(co);
  REQUIRE(cvode.status().ok());
  const Flight b = fly(pendulum::Params{}, disturbed_world(), kHanging, kTarget, o, cvode);
  REQUIRE(a.result.status == RunStatus::ok);
  REQUIRE(b.result.status == RunStatus::ok);
  REQUIRE(a.rows.size() == 5001);
  REQUIRE(b.rows.size() == a.rows.size());
  double d_phi = 0, d_rate = 0;
  for (std::size_t k = 0; k < a.rows.size(); ++k) {
    d_phi = std::max(d_phi, std::abs(a.rows[k].phi - b.rows[k].phi));
    d_rate = std::max(d_rate, std::abs(a.rows[k].phi_dot - b.rows[k].phi_dot));
  }
  CHECK(d_phi < 1e-6);
  CHECK(d_rate < 1e-5);
  CHECK(b.csv.substr(0, b.csv.find('\n')) == "t,phi,phi_dot,phi_ref,torque,disturbance,s,z");
}
#endif

TEST_CASE("second plant: leaving the pendulum's envelope stops the run with its reason",
          "[sim][second_plant][envelope]") {
  // Asked for 1 rad with |phi| <= 0.5 rad allowed: the run stops at the first sample beyond.
  pendulum::World w;
  w.phi_max = 0.5;
  LoopOptions o;
  o.duration = 10.0;
  o.sample_time = 1e-3;
  const Flight f =
      fly(pendulum::Params{}, w, kHanging, kTarget, o, aug::sim::Rk4PlantIntegrator{1});
  REQUIRE(f.result.status == RunStatus::envelope);
  CHECK(contains(f.result.reason, "envelope: |phi| > phi_max at t="));
  REQUIRE(f.rows.size() >= 2);
  CHECK(f.result.samples == long(f.rows.size()));
  CHECK(f.result.t_end < 10.0);
  CHECK(f.result.first_exit_time == f.result.t_end);
  CHECK(f.rows.back().t == f.result.t_end);
  CHECK(std::abs(f.rows.back().phi) > 0.5);  // the row of the exit is recorded ...
  for (std::size_t k = 0; k + 1 < f.rows.size(); ++k)
    REQUIRE(std::abs(f.rows[k].phi) <= 0.5);  // ... and it is the first outside
  char at[64];
  std::snprintf(at, sizeof at, "at t=%.6g s", f.result.t_end);
  CHECK(contains(f.result.reason, at));
  // The CSV holds the same rows: header + samples.
  CHECK(lines_of(f.csv).size() == 1 + f.rows.size());

  // Told to go on: the first exit stays the status, the run reaches the end.
  LoopOptions on = o;
  on.continue_past_envelope = true;
  const Flight g =
      fly(pendulum::Params{}, w, kHanging, kTarget, on, aug::sim::Rk4PlantIntegrator{1});
  REQUIRE(g.result.status == RunStatus::envelope);
  CHECK(g.result.first_exit_time == f.result.first_exit_time);
  CHECK(std::strcmp(g.result.reason, f.result.reason) == 0);
  CHECK(g.result.samples == 10001);
  CHECK(g.result.t_end == Approx(10.0).margin(1e-12));
  CHECK(std::abs(g.rows.back().phi - kTarget) < 1e-4);

  // The rate limit is the other reason.
  pendulum::World slow;
  slow.rate_max = 0.5;
  const Flight r =
      fly(pendulum::Params{}, slow, kHanging, kTarget, o, aug::sim::Rk4PlantIntegrator{1});
  REQUIRE(r.result.status == RunStatus::envelope);
  CHECK(contains(r.result.reason, "envelope: |phi_dot| > rate_max at t="));
}

// SPDX-License-Identifier: MIT
// The holding law (aug/control/holding_law.hpp) and the pump's volume law
// (aug/control/pump_volume_law.hpp): the predicted noise response against a simulated one, the
// design from the declared noise, the hand-over and its way back on the linear sampled plant.

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "aug/control/buoyancy_controller.hpp"
#include "aug/control/discrete_sliding_pitch_controller.hpp"

using namespace aug;
using namespace aug::control;

// Own namespace: the executable is a unity build (tests/control/CMakeLists.txt).
namespace test_holding_law {

namespace {

constexpr double deg = 3.14159265358979323846 / 180.0;

// Datasheet noise: 0.1 deg, 0.2 deg/s, 0.1 mm, 0.5 mm/s.
PitchNoise datasheet() {
  PitchNoise n;
  n.theta = 0.1 * deg;
  n.omega2 = 0.2 * deg;
  n.r_p1 = 1e-4;
  n.r_p1_dot = 5e-4;
  return n;
}

LqiDesign design_at(double T) {
  LqiDesign d;
  d.T = T;
  d.trim = compute_trim(GliderParameters<double>{}, 25 * deg, 0.3).value();
  d.q_theta = 1e3 * std::pow(T, 5.0 / 3.0);
  d.q_integral = 1e3;
  d.r = 1e2;
  return d;
}

struct Flown {
  double mean_error = 0;  // mean |theta - theta_d| over the last `window` [rad]
  double travel = 0;      // mean |r_c[k] - r_c[k-1]| / T over the last `window` [m/s]
  double held_share = 0;  // share of the last `window` the holding law flew
  bool released = false;  // the holding law gave the manoeuvre gains back after a step
};

// The linear sampled plant (command-filter model) under the law c with measurement noise: the
// reference steps by `step` at t = 0 and, with `second_step`, again at 2/3 of the run.
Flown fly(DiscreteSlidingPitchController<double>& c, const SampledPitchModel& m, double step,
          double duration, double window, const PitchNoise& noise, unsigned seed,
          double second_step = 0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01;
  const Trim<double>& t = m.trim;
  Eigen::Matrix<double, 6, 1> y = Eigen::Matrix<double, 6, 1>::Zero();
  const double sigma[6] = {noise.theta, noise.omega2, noise.v1,
                           noise.v3,    noise.r_p1,   noise.r_p1_dot};
  PitchReference<double> ref;
  ref.theta_d = t.theta + step;
  Flown out;
  const int n = static_cast<int>(duration / m.T), late = static_cast<int>(window / m.T);
  const int k2 = second_step != 0 ? 2 * n / 3 : n;
  double prev = t.r_p1;
  int counted = 0, held = 0;
  for (int k = 0; k < n; ++k) {
    if (k == k2) ref.theta_d += second_step;
    GliderState<double> x = t.state();
    for (int i = 0; i < 6; ++i)
      x[i] += y[i] + sigma[i] * n01(rng);
    const bool was_holding = c.holding();
    const auto s = c.update(x, ref);
    if (k >= k2 && was_holding && !c.holding()) out.released = true;
    if (k >= n - late && k < k2) {
      out.mean_error += std::abs(t.theta + y[0] - ref.theta_d);
      out.travel += std::abs(s.r_c - prev) / m.T;
      held += s.holding;
      ++counted;
    }
    prev = s.r_c;
    const Eigen::Matrix<double, 6, 1> yn =
        m.Ad.topLeftCorner<6, 6>() * y + m.Bd.head<6>() * (s.r_c - t.r_p1);
    y = yn;
  }
  if (counted > 0) {
    out.mean_error /= counted;
    out.travel /= counted;
    out.held_share = double(held) / counted;
  }
  return out;
}

DiscreteSlidingPitchController<double> law(const DiscreteSlidingParams<double>& p) {
  const auto c = DiscreteSlidingPitchController<double>::create(p);
  REQUIRE(c.ok());
  return c.value();
}

}  // namespace

TEST_CASE("holding law: the predicted noise response is the simulated one", "[holding]") {
  for (const double T : {0.25, 4.0}) {
    CAPTURE(T);
    const auto d = design_lqi<double>(design_at(T));
    REQUIRE(d.ok());
    const NoiseResponse predicted = predict_noise_response(d.value(), datasheet());
    DiscreteSlidingParams<double> p;
    p.lqi = d.value().params;
    auto c = law(p);
    REQUIRE(c.bumpless_start(d.value().model.trim.state(), {d.value().model.trim.theta}).ok());
    // Around the trim, no step: the whole error is the noise's.
    const Flown f = fly(c, d.value().model, 0, 4000 * T, 3000 * T, datasheet(), 7);
    CHECK(f.mean_error == Approx(predicted.pitch_error).epsilon(0.1));
    CHECK(f.travel == Approx(predicted.command_travel).epsilon(0.1));
  }
}

TEST_CASE("holding law: designed from the declared noise", "[holding]") {
  SECTION("no noise: no holding law") {
    const auto h = design_holding<double>(design_at(1), PitchNoise{});
    REQUIRE(h.ok());
    CHECK_FALSE(h.value().params.active());
  }
  for (const double T : {0.25, 1.0, 4.0}) {
    CAPTURE(T);
    const HoldingTargets targets;
    const auto h = design_holding<double>(design_at(T), datasheet(), targets);
    REQUIRE(h.ok());
    const auto& v = h.value();
    CHECK(v.params.active());
    CHECK(v.r > design_at(T).r);
    // The manoeuvre gains miss the targets (why there is a holding law), the holding gain meets
    // them, and one step less of the input weight would not.
    CHECK((v.manoeuvre.pitch_error > targets.pitch_error ||
           v.manoeuvre.command_travel > targets.command_travel));
    CHECK(v.holding.pitch_error <= targets.pitch_error);
    CHECK(v.holding.command_travel <= targets.command_travel);
    LqiDesign lighter = design_at(T);
    lighter.r = v.r / 2;
    const NoiseResponse l =
        predict_noise_response(design_lqi<double>(lighter).value(), datasheet());
    CHECK((l.pitch_error > targets.pitch_error || l.command_travel > targets.command_travel));
    CHECK(v.params.release == Approx(3 * v.params.band));
    CHECK(v.params.band > 3 * datasheet().theta);
  }
  HoldingTargets bad;
  bad.pitch_error = -1;
  const auto refused = design_holding<double>(design_at(1), datasheet(), bad);
  REQUIRE_FALSE(refused.ok());
  CHECK(std::string(refused.error().field) == "hold.pitch_error");
  PitchNoise nan_noise = datasheet();
  nan_noise.omega2 = std::nan("");
  CHECK_FALSE(design_holding<double>(design_at(1), nan_noise).ok());
}

TEST_CASE("holding law: hands over once arrived, quiets the command, and gives it back",
          "[holding]") {
  const double T = 1.0;
  const auto d = design_lqi<double>(design_at(T));
  REQUIRE(d.ok());
  const auto h = design_holding<double>(design_at(T), datasheet());
  REQUIRE(h.ok());
  DiscreteSlidingParams<double> fast, holding;
  fast.lqi = holding.lqi = d.value().params;
  holding.hold = h.value().params;
  const SampledPitchModel& m = d.value().model;
  double err_fast = 0, err_hold = 0, travel_fast = 0, travel_hold = 0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    auto a = law(fast), b = law(holding);
    REQUIRE(a.bumpless_start(m.trim.state(), {m.trim.theta}).ok());
    REQUIRE(b.bumpless_start(m.trim.state(), {m.trim.theta}).ok());
    const Flown fa = fly(a, m, 2 * deg, 600, 300, datasheet(), seed);
    const Flown fb = fly(b, m, 2 * deg, 600, 300, datasheet(), seed);
    CHECK(fa.held_share == 0);
    CHECK(fb.held_share == 1);  // held over the whole window
    err_fast += fa.mean_error / 3;
    err_hold += fb.mean_error / 3;
    travel_fast += fa.travel / 3;
    travel_hold += fb.travel / 3;
  }
  CHECK(err_hold < 0.3 * err_fast);
  CHECK(travel_hold < 0.05 * travel_fast);
  CHECK(err_hold < 0.05 * deg);
  // A new reference: the manoeuvre gains take over at its first sample.
  auto c = law(holding);
  REQUIRE(c.bumpless_start(m.trim.state(), {m.trim.theta}).ok());
  const Flown f = fly(c, m, 2 * deg, 600, 300, datasheet(), 4, 5 * deg);
  CHECK(f.released);
  // reset() forgets the hand-over.
  c.reset();
  CHECK_FALSE(c.holding());
}

TEST_CASE("pump volume law: on beyond the hysteresis, lands on the setpoint, ignores noise",
          "[pump]") {
  BuoyancyControllerParams<double> p;
  p.law = BuoyancyLaw::volume;
  p.u_b_max = 0.025;
  p.m_b_min = 0;
  p.m_b_max = 2;
  p.hysteresis = 0.005;
  auto created = BuoyancyController<double>::create(p);
  REQUIRE(created.ok());
  auto b = created.value();
  BuoyancyReference<double> ref;
  ref.m_b_d = 1.0;
  const double dt = 1.0;
  // Within the hysteresis: off.
  CHECK(b.update(1.004, ref, dt) == 0);
  CHECK(b.update(0.996, ref, dt) == 0);
  // Beyond it: on at the limit, then the landing rate, then off.
  double m_b = 0.95;
  int samples = 0, switches = 0;
  double last = 0;
  for (; samples < 10; ++samples) {
    const double u = b.update(m_b, ref, dt);
    CHECK(std::abs(u) <= p.u_b_max);
    if ((u > 0) != (last > 0) || (u < 0) != (last < 0)) ++switches;
    last = u;
    m_b += u * dt;
  }
  CHECK(m_b == Approx(1.0).margin(1e-12));
  CHECK(switches == 2);  // on, off
  // Measurement noise of sigma = h / 5 about the setpoint: a start is a 5-sigma sample, 0.57
  // expected in a million samples (a rate law reverses at every other one).
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.001);
  int starts = 0;
  for (int k = 0; k < 1000000; ++k) {
    const double u = b.update(1.0 + noise(rng), ref, dt);
    if (u != 0 && last == 0) ++starts;
    last = u;
  }
  CHECK(starts <= 3);
  // The tank: no pumping in at its top.
  ref.m_b_d = 3.0;
  CHECK(b.update(2.0, ref, dt) == 0);
  // A non-finite sample or step is refused, the last command held.
  CHECK(b.update(std::nan(""), ref, dt) == 0);
  CHECK(b.fault());
  b.clear_fault();
  CHECK(b.update(1.5, ref, 0.0) == 0);
  CHECK(b.fault());
  // The volume law has no continuous form.
  CHECK_FALSE(b.continuous(1.0, ref, 0.0).valid);
  p.hysteresis = -1;
  const auto refused = BuoyancyController<double>::create(p);
  REQUIRE_FALSE(refused.ok());
  CHECK(std::string(refused.error().field) == "hysteresis");
}

}  // namespace test_holding_law

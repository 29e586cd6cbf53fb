// SPDX-License-Identifier: MIT
// PitchReferenceShaper: its bounds, no overshoot, the linear triple pole, validation, faults,
// float; and on the glider with the designed cascade: the angle of attack on the paper's
// manoeuvre and on +-40 deg reversals with the plant's hydrodynamics x0.7..1.3.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/control/paper_gains.hpp"
#include "aug/control/pitch_reference_shaper.hpp"
#include "aug/model/glider.hpp"
#include "aug/model/trim.hpp"
#include "glider_rk4.hpp"

using namespace aug;
using namespace aug::control;

namespace {
constexpr double deg = 3.14159265358979323846 / 180.0;

using aug::test::rk4_step;
}  // namespace

TEMPLATE_TEST_CASE("Shaper: bounds hold exactly, no overshoot, target reached", "[control][shaper]",
                   float, double) {
  using S = TestType;
  const PitchReferenceShaperParams<S> p{};
  auto sh = PitchReferenceShaper<S>::create(p).value();
  for (const double step_deg : {50.0, -80.0, 1.0}) {
    sh.reset(S(0));
    const S target = S(step_deg * deg);
    S peak_rate = 0, peak_acc = 0, over = 0;
    for (int k = 0; k < 60000; ++k) {
      const PitchReference<S> r = sh.step(target, S(1e-3));
      peak_rate = std::max(peak_rate, S(std::abs(r.theta_d_dot)));
      peak_acc = std::max(peak_acc, S(std::abs(r.theta_d_ddot)));
      over = std::max(over, S((r.theta_d - target) * (target > 0 ? 1 : -1)));
    }
    INFO(step_deg << " deg: rate " << peak_rate << ", accel " << peak_acc << ", overshoot "
                  << over);
    CHECK(peak_rate <= p.rate_max);
    CHECK(peak_acc <= p.accel_max);
    CHECK(over <= S(1e-4) * std::abs(target));
    // float: near the target dt * theta_d_dot falls below half an ulp of theta_d (~1 rad) and
    // the approach stops within ~5e-5 rad (0.003 deg).
    const double tol = sizeof(S) == sizeof(float) ? 1e-4 : 1e-5 * std::abs(double(target));
    CHECK(std::abs(double(sh.reference().theta_d - target)) <= tol);
    CHECK_FALSE(sh.fault());
  }
}

TEST_CASE("Shaper: a small step is the critically damped triple pole", "[control][shaper]") {
  PitchReferenceShaperParams<double> p;  // 0.1 deg: far inside the rate and accel bounds
  auto sh = PitchReferenceShaper<double>::create(p).value();
  sh.reset(0);
  const double a = 0.1 * deg, w = p.omega, dt = 1e-4;
  double worst = 0;
  for (int k = 1; k <= 100000; ++k) {
    const double t = k * dt, th = sh.step(a, dt).theta_d;
    // Step response of w^3 / (s + w)^3.
    const double exact = a * (1 - std::exp(-w * t) * (1 + w * t + w * w * t * t / 2));
    worst = std::max(worst, std::abs(th - exact));
  }
  INFO("worst deviation " << worst / a << " of the step");
  CHECK(worst <= 1e-3 * a);
}

TEST_CASE("Shaper: parameters refused with the field named; bad samples held",
          "[control][shaper]") {
  const auto field = [](const PitchReferenceShaperParams<double>& p) {
    const auto r = PitchReferenceShaper<double>::create(p);
    REQUIRE_FALSE(r);
    return std::string(r.error().field);
  };
  for (const double bad : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    PitchReferenceShaperParams<double> p;
    p.omega = bad;
    CHECK(field(p) == "omega");
    p = {};
    p.rate_max = bad;
    CHECK(field(p) == "rate_max");
    p = {};
    p.accel_max = bad;
    CHECK(field(p) == "accel_max");
  }
  PitchReferenceShaperParams<double> p;
  p.accel_max = p.omega * p.rate_max / 3 * 0.9;  // less deceleration than the rate loop asks for
  const auto r = PitchReferenceShaper<double>::create(p);
  REQUIRE_FALSE(r);
  CHECK(std::string(r.error().field) == "accel_max");
  CHECK(r.error().has_limit);

  auto sh = PitchReferenceShaper<double>::create({}).value();
  sh.reset(0.1);
  sh.step(0.5, 1e-3);
  const PitchReference<double> before = sh.reference();
  for (const auto& [target, dt] : {std::pair<double, double>{std::nan(""), 1e-3},
                                   {0.5, 0.0},
                                   {0.5, -1e-3},
                                   {0.5, std::nan("")}}) {
    const PitchReference<double> held = sh.step(target, dt);
    CHECK(held.theta_d == before.theta_d);
    CHECK(held.theta_d_dot == before.theta_d_dot);
  }
  CHECK(sh.fault());
  sh.reset(0.0);
  CHECK_FALSE(sh.fault());
}

namespace {
struct Flight {
  double alpha_max = 0, r_max = 0, settle = 0;
  bool stalled = false;
};

/// Glide xi0 -> xi1 at 0.3 m/s with the designed cascade on a plant whose hydrodynamics are
/// `hydro` x nominal from t = 0 (the controller's model stays nominal); theta_d shaped.
Flight fly(double xi0, double xi1, double hydro, Algorithm kind, double T) {
  const GliderParameters<double> nominal;
  GliderParameters<double> pp = nominal;
  pp.hydro = nominal.hydro.scaled(hydro);
  const GliderModel<double> plant(pp);
  const auto from = compute_trim(nominal, xi0 * deg, 0.3).value();
  const auto to = compute_trim(nominal, xi1 * deg, 0.3).value();
  auto c = CascadeController<double>::create(designed_cascade<double>(kind)).value();
  auto sh = PitchReferenceShaper<double>::create({}).value();
  sh.reset(from.theta);
  GliderReference<double> ref;
  ref.buoyancy.m_b_d = to.m_b;
  GliderState<double> x = from.state();
  const double dt = 1e-3;
  Flight f;
  for (long k = 0; k <= long(T / dt); ++k) {
    const double t = double(k) * dt;
    ref.pitch = sh.step(to.theta, dt);
    const ControlSample<double> cs = c.update(x, ref, dt);
    const double alpha = std::abs(GliderModel<double>::alpha(x));
    f.alpha_max = std::max(f.alpha_max, alpha);
    f.r_max = std::max(f.r_max, std::abs(x[state::r_p1]));
    if (alpha > 20 * deg || x[state::v1] <= 0) {
      f.stalled = true;
      break;
    }
    if (std::abs(x[state::theta] - to.theta) > 0.02 * std::abs(to.theta - from.theta)) f.settle = t;
    x = rk4_step(plant, x, cs.u, dt);
  }
  return f;
}
}  // namespace

TEST_CASE("Shaped pitch reference: alpha <= 15 deg on -25 -> +25, no stall on +-40 deg reversals",
          "[control][shaper][glider]") {
  const Algorithm kind = GENERATE(Algorithm::stw, Algorithm::generalized);
  for (const double hydro : {0.7, 1.0, 1.3}) {
    for (const auto& [from, to] : {std::pair<double, double>{-25, 25}, {-40, 40}, {40, -40}}) {
      const Flight f = fly(from, to, hydro, kind, 30);
      INFO((kind == Algorithm::stw ? "STW" : "VGSTW")
           << " " << from << " -> " << to << " deg, hydro x" << hydro << ": alpha <= "
           << f.alpha_max / deg << " deg, |r_p1| <= " << f.r_max << ", settled at " << f.settle);
      CHECK_FALSE(f.stalled);  // alpha stays below the 20 deg stall envelope
      // The default bounds (8 deg/s, 4 deg/s^2) reach 15.5 deg on a 40 deg reversal at x0.7.
      if (from == -25) CHECK(f.alpha_max <= 15 * deg);
      CHECK(f.alpha_max <= 17 * deg);
      CHECK(f.r_max <= 0.1);
      CHECK(f.settle <= 20);
    }
  }
}

// SPDX-License-Identifier: MIT
#include "aug/control/vertical_speed_guidance.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "aug/control/control_sample.hpp"

namespace {
using aug::control::GuidedController;
using aug::control::VerticalSpeedGuidance;
using aug::control::VerticalSpeedGuidanceParams;
namespace state = aug::state;

/// A stand-in two-channel controller: returns the ballast reference it was given as u_b.
struct EchoLoop {
  aug::control::ControlSample<double> update(const aug::GliderState<double>&,
                                             const aug::control::GliderReference<double>& ref,
                                             double,
                                             const aug::control::KnownDisturbance<double>&) {
    aug::control::ControlSample<double> s;
    s.u[aug::input::u_b] = ref.buoyancy.m_b_d;
    return s;
  }
};
}  // namespace

TEMPLATE_TEST_CASE("guidance: the depth rate of a state", "[control][guidance]", float, double) {
  aug::GliderState<TestType> x = aug::GliderState<TestType>::Zero();
  x[state::theta] = TestType(-0.4);
  x[state::v1] = TestType(0.3);
  x[state::v3] = TestType(0.01);
  const TestType expected = TestType(-0.3 * std::sin(-0.4) + 0.01 * std::cos(-0.4));
  CHECK(VerticalSpeedGuidance<TestType>::depth_rate(x) == Approx(expected).epsilon(1e-6));
}

TEMPLATE_TEST_CASE("guidance: too slow a dive adds ballast, too fast removes it; a climb mirrors",
                   "[control][guidance]", float, double) {
  VerticalSpeedGuidanceParams<TestType> p;
  p.z_dot_command = TestType(0.1);
  REQUIRE(p.validate().ok());
  VerticalSpeedGuidance<TestType> g(p);
  CHECK(g.update(TestType(1), TestType(0.05), TestType(0.01)) > TestType(1));
  g.reset();
  CHECK(g.update(TestType(1), TestType(0.15), TestType(0.01)) < TestType(1));
  p.z_dot_command = TestType(-0.1);  // a climb: rising too fast (-0.15) needs weight
  VerticalSpeedGuidance<TestType> c(p);
  CHECK(c.update(TestType(1), TestType(-0.15), TestType(0.01)) > TestType(1));
}

TEST_CASE("guidance: bounded to trim +- delta_max and the tank, no wind-up",
          "[control][guidance]") {
  VerticalSpeedGuidanceParams<double> p;
  p.z_dot_command = 0.1;
  p.delta_max = 0.2;
  p.m_b_max = 1.1;
  VerticalSpeedGuidance<double> g(p);
  double out = 0;
  for (int k = 0; k < 100000; ++k)  // 100 s of a stalled dive
    out = g.update(1.0, 0.0, 0.001);
  CHECK(out == 1.1);  // the tank, before trim + delta_max = 1.2
  const double frozen = g.integral();
  CHECK(frozen < 0.1 + 1e-9);
  // Back at the command: the output leaves the bound at once (no integral to unwind).
  for (int k = 0; k < 20000; ++k)
    out = g.update(1.0, 0.2, 0.001);
  CHECK(out < 1.1);
  CHECK_FALSE(VerticalSpeedGuidanceParams<double>{0, 1, 0, 5, 0.3, 0, 2}.validate().ok());
  CHECK_FALSE(VerticalSpeedGuidanceParams<double>{0.1, 0, 0, 5, 0.3, 0, 2}.validate().ok());
}

TEST_CASE("guidance: the guided controller flies the guided ballast reference",
          "[control][guidance]") {
  VerticalSpeedGuidanceParams<double> p;
  p.z_dot_command = 0.1;
  GuidedController<EchoLoop> guided(EchoLoop{}, p);
  aug::GliderState<double> x = aug::GliderState<double>::Zero();
  x[state::v1] = 0.3;
  x[state::theta] = -0.1;  // z_dot ~ 0.03: too slow
  aug::control::GliderReference<double> ref;
  ref.buoyancy.m_b_d = 1.0;
  const auto s = guided.update(x, ref, 0.001);
  CHECK(s.m_b_d_used > 1.0);
  CHECK(s.u[aug::input::u_b] == s.m_b_d_used);
  CHECK(s.z_dot_command == 0.1);
  STATIC_REQUIRE(aug::control::is_guided<GuidedController<EchoLoop>>::value);
}

TEST_CASE(
    "guidance: a mission's leg holds the correction through the inflection, then flies the "
    "new command with the integral kept",
    "[control][guidance]") {
  VerticalSpeedGuidanceParams<double> p;
  p.z_dot_command = 0.1;
  p.k_p = 1.0;
  p.k_i = 0.05;
  VerticalSpeedGuidance<double> g(p);
  for (int k = 0; k < 10000; ++k)  // 10 s of a dive 2 cm/s too slow: the integral grows
    (void)g.update(1.0, 0.08, 0.001);
  const double integral = g.integral();
  REQUIRE(integral > 0.009);  // ~ k_i 0.02 m/s 10 s
  // The inflection: the depth rate swings through 0 to the climb's; held, the output is the
  // new trim plus the integral, however large the error, and the integral does not move.
  g.set_command(-0.1);
  for (int k = 0; k < 5000; ++k) {
    const double out = g.hold(0.9, 0.1 - 4e-5 * k, 0.001);
    CHECK(out == Approx(0.9 + integral).epsilon(1e-12));
  }
  CHECK(g.integral() == integral);
  CHECK(g.command() == -0.1);
  // Released at the climb's command: the error is 0, the output is still trim + integral (the
  // filter followed the depth rate during the hold).
  for (int k = 0; k < 30000; ++k)
    (void)g.hold(0.9, -0.1, 0.001);
  CHECK(g.update(0.9, -0.1, 0.001) == Approx(0.9 + integral).margin(1e-3));
  // Without the hold the same swing winds the integral up (what the hold prevents).
  VerticalSpeedGuidance<double> free(p);
  free.set_command(-0.1);
  for (int k = 0; k < 5000; ++k)
    (void)free.update(0.9, 0.1 - 4e-5 * k, 0.001);
  CHECK(free.integral() < -0.02);
  // The guided controller: set_leg's command reaches the sample, and the hold.
  GuidedController<EchoLoop> guided(EchoLoop{}, p);
  guided.set_leg(-0.127, true);
  aug::GliderState<double> x = aug::GliderState<double>::Zero();
  aug::control::GliderReference<double> ref;
  ref.buoyancy.m_b_d = 0.95;
  const auto s = guided.update(x, ref, 0.001, {});
  CHECK(s.z_dot_command == -0.127);
  CHECK(s.m_b_d_used == 0.95);  // held: trim + integral 0, though the error is 0.127 m/s
}

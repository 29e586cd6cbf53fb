// SPDX-License-Identifier: MIT
// The LQI outer law on the full nonlinear glider (RK4 at 1 ms): the paper's manoeuvre, a -25 deg
// dive to a +25 deg climb, with the law running every T = 1 s and 4 s, designed on the climb
// trim with the command-filter mass model. Between the autopilot's samples r_c is held; the mass
// follows the command filter through a stand-in for the cascade's inner loop (a linear tracking
// law, double pole at 20 rad/s: an ideal drive); the ballast goes to the climb trim's at the
// paper's 0.025 kg/s limit.

#include <catch2/catch.hpp>
#include <cmath>

#include "aug/control/command_filter.hpp"
#include "aug/control/lqi_pitch_controller.hpp"
#include "glider_rk4.hpp"

using namespace aug;
using namespace aug::control;

// Own namespace: the executable is a unity build (tests/control/CMakeLists.txt).
namespace test_lqi_nonlinear {

namespace {
constexpr double deg = 3.14159265358979323846 / 180.0;

struct Flight {
  double settle = 0;       // last time |theta - theta_d| > 0.1 deg [s]
  double late_error = 0;   // max |theta - theta_d| over the last 20 s [rad]
  double late_travel = 0;  // mass travel over the last 20 s [m]
  double max_command = 0;  // max |r_c| [m]
  double final_r_p1 = 0;   // [m]
};

Flight fly(double T, double q_theta, double duration) {
  const GliderParameters<double> gp;
  const GliderModel<double> plant(gp);
  const Trim<double> from = compute_trim(gp, -25 * deg, 0.3).value();
  const Trim<double> to = compute_trim(gp, 25 * deg, 0.3).value();
  LqiDesign d;
  d.T = T;
  d.trim = to;
  d.q_theta = q_theta;
  d.q_integral = 1e3;
  d.r = 1e2;
  d.r_p1_max = 0.1;
  const auto design = design_lqi<double>(d);
  REQUIRE(design.ok());
  auto lqi = LqiPitchController<double>::create(design.value().params).value();
  const CommandFilter<double> filter{d.filter};
  GliderState<double> x = from.state();
  FilterState<double> fs{x[state::r_p1], 0.0};
  PitchReference<double> ref;
  ref.theta_d = to.theta;
  const double dt = 1e-3;
  const long per_sample = std::lround(T / dt), n = std::lround(duration / dt);
  double r_c = x[state::r_p1];
  Flight out;
  for (long k = 0; k < n; ++k) {
    if (k % per_sample == 0) {
      const LqiSample<double> s = lqi.update(x, ref);
      REQUIRE_FALSE(s.held);
      r_c = s.r_c;
      out.max_command = std::max(out.max_command, std::abs(r_c));
    }
    const double w1 = filter.acceleration(fs, r_c) + 400 * (fs.r - x[state::r_p1]) +
                      40 * (fs.r_dot - x[state::r_p1_dot]);
    const double u_b = std::max(-0.025, std::min(0.025, 0.5 * (to.m_b - x[state::m_b])));
    fs = filter.step(fs, r_c, dt);
    const double r_before = x[state::r_p1];
    x = test::rk4_step(plant, x, GliderInput<double>(w1, u_b), dt);
    const double e = std::abs(x[state::theta] - to.theta);
    if (e > 0.1 * deg) out.settle = (k + 1) * dt;
    if ((k + 1) * dt > duration - 20) {
      out.late_error = std::max(out.late_error, e);
      out.late_travel += std::abs(x[state::r_p1] - r_before);
    }
  }
  out.final_r_p1 = x[state::r_p1];
  return out;
}
}  // namespace

TEST_CASE("LQI on the nonlinear glider: dive to climb at T = 1 s and 4 s", "[lqi][nonlinear]") {
  // Measured: settling 9.40 s (T = 1 s) and 23.82 s (T = 4 s); in the last 20 s the error is
  // below 5e-6 / 4e-5 deg and the mass moves 0.002 mm/min.
  struct Case {
    double T, q_theta, settle_max, error_max;
  };
  const Trim<double> to = compute_trim(GliderParameters<double>{}, 25 * deg, 0.3).value();
  for (const Case c : {Case{1.0, 1e3, 12.0, 1e-4 * deg}, Case{4.0, 1e4, 28.0, 1e-3 * deg}}) {
    CAPTURE(c.T);
    const Flight f = fly(c.T, c.q_theta, 90);
    CHECK(f.settle <= c.settle_max);
    CHECK(f.settle >= 4.0);  // a 50 deg manoeuvre is not instantaneous: the run really flew
    CHECK(f.late_error < c.error_max);
    CHECK(f.late_travel < 0.05e-3 / 3);  // < 0.05 mm/min
    CHECK(f.max_command <= 0.1);
    CHECK(f.final_r_p1 == Approx(to.r_p1).margin(1e-5));
  }
}

}  // namespace test_lqi_nonlinear

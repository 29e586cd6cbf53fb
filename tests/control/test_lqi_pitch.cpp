// SPDX-License-Identifier: MIT
// The sampled longitudinal model and the LQI pitch law at the autopilot's sample time
// (aug/model/sampled_pitch_model.hpp, aug/control/lqi_pitch_controller.hpp): the model against
// the existing linearisation, the closed loop of the linear sampled model at T = 0.25, 1, 4, 8 s,
// a step response with zero steady-state error, anti-windup at the rail, the dead zone, refusals,
// float and double.

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "aug/control/lqi_pitch_controller.hpp"
#include "aug/model/linearize.hpp"

using namespace aug;
using namespace aug::control;

// Own namespace: the executable is a unity build (tests/control/CMakeLists.txt).
namespace test_lqi_pitch {

namespace {

constexpr double deg = 3.14159265358979323846 / 180.0;

Trim<double> climb() {
  return compute_trim(GliderParameters<double>{}, 25 * deg, 0.3).value();
}

// The weights of docs/autopilot-rate.md: a heavier pitch weight at the longer sample times.
LqiDesign design_at(double T, MassModel mass) {
  LqiDesign d;
  d.T = T;
  d.trim = climb();
  d.mass = mass;
  d.q_theta = T <= 0.25 ? 1e2 : (T <= 1 ? 1e3 : 1e4);
  d.q_integral = 1e3;
  d.r = 1e2;
  return d;
}

struct Step {
  double settle = 0;       // last time outside 2 % of the step [s]
  double final_error = 0;  // |theta - theta_d| at the end [rad]
  double max_travel = 0;   // max |r_c - r_p1*| [m]
  double overshoot = 0;    // peak past the reference, fraction of the step
  bool at_rail = false;
};

// The linear sampled plant (deviations from the trim) under the controller itself, reference step
// `step` [rad]; `offset` [m]: a constant mass-position error the plant sees (r = r_c + offset),
// i.e. a constant moment the model does not know.
template <class S>
Step step_response(const LqiDesignResult<S>& r, double step, double duration, double offset = 0,
                   double rail = 0.1) {
  LqiPitchParams<S> p = r.params;
  p.r_p1_max = S(rail);
  auto c = LqiPitchController<S>::create(p).value();
  const SampledPitchModel& m = r.model;
  const int np = m.n - 1;
  const Trim<double>& t = m.trim;
  Eigen::Matrix<double, 6, 1> y = Eigen::Matrix<double, 6, 1>::Zero();
  PitchReference<S> ref;
  ref.theta_d = S(t.theta + step);
  Step out;
  const int n = static_cast<int>(duration / m.T);
  for (int k = 0; k < n; ++k) {
    GliderState<double> x = t.state();
    x[state::theta] += y[0];
    x[state::omega2] = y[1];
    x[state::v1] += y[2];
    x[state::v3] += y[3];
    if (np == 6) {
      x[state::r_p1] += y[4];
      x[state::r_p1_dot] = y[5];
    }
    const LqiSample<S> s = c.update(x.cast<S>(), ref);
    const double u = double(s.r_c) - t.r_p1;
    const double e = y[0] - step;
    if (std::abs(e) > 0.02 * std::abs(step)) out.settle = (k + 1) * m.T;
    out.final_error = std::abs(e);
    out.overshoot = std::max(out.overshoot, y[0] / step - 1);
    out.max_travel = std::max(out.max_travel, std::abs(u));
    out.at_rail = out.at_rail || s.at_rail;
    const Eigen::Matrix<double, 6, 1> yn =
        m.Ad.topLeftCorner<6, 6>() * y + m.Bd.head<6>() * (u + offset);
    y = yn;
  }
  return out;
}

}  // namespace

TEST_CASE("sampled pitch model: continuous part matches the existing linearisation", "[lqi]") {
  const GliderParameters<double> gp;
  const Trim<double> t = climb();
  const auto held = sample_pitch_model(gp, t, 4.0, MassModel::held);
  REQUIRE(held.ok());
  CHECK(held.value().n == 5);
  const Eigen::Matrix4d J = locked_mass_jacobian(GliderModel<double>(gp), t.state());
  CHECK((held.value().A.topLeftCorner<4, 4>() - J).cwiseAbs().maxCoeff() < 1e-9);
  // The integral row: q[k+1] = q[k] + T theta[k].
  CHECK(held.value().Ad(4, 0) == 4.0);
  CHECK(held.value().Ad(4, 4) == 1.0);
  CHECK(held.value().Bd[4] == 0.0);
  // Pitch falls as the mass goes forward: the gravity moment -m_p g r_p1 cos(theta).
  CHECK(held.value().B[1] < 0);

  const auto filt = sample_pitch_model(gp, t, 1.0, MassModel::command_filter);
  REQUIRE(filt.ok());
  CHECK(filt.value().n == 7);
  const auto& A = filt.value().A;
  CHECK(A(0, 1) == Approx(1.0).epsilon(1e-8));    // theta_dot = omega2
  CHECK(A(4, 5) == Approx(1.0).epsilon(1e-8));    // r_p1_dot
  CHECK(A(5, 4) == Approx(-16.0).epsilon(1e-6));  // -omega_f^2 (omega_f = 4 rad/s)
  CHECK(A(5, 5) == Approx(-8.0).epsilon(1e-6));   // -2 zeta omega_f
  CHECK(filt.value().B[5] == Approx(16.0).epsilon(1e-6));
  // At rest the mass ends where it is sent: the ZOH of the filter has unit DC gain.
  const auto& Ad = filt.value().Ad;
  const auto& Bd = filt.value().Bd;
  Eigen::Matrix2d F = Ad.block<2, 2>(4, 4);
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  for (int k = 0; k < 20; ++k)
    r = F * r + Bd.segment<2>(4);
  CHECK(r[0] == Approx(1.0).epsilon(1e-9));  // 20 s held
  CHECK(std::abs(r[1]) < 1e-9);
  const auto bad = sample_pitch_model(gp, t, 0.0, MassModel::held);
  REQUIRE_FALSE(bad.ok());
  CHECK(std::string(bad.error().field) == "T");
}

TEST_CASE("LQI: the sampled closed loop is stable at 0.25, 1, 4 and 8 s", "[lqi]") {
  for (const MassModel mass : {MassModel::command_filter, MassModel::held}) {
    for (const double T : {0.25, 1.0, 4.0, 8.0}) {
      CAPTURE(T, int(mass));
      const auto r = design_lqi<double>(design_at(T, mass));
      REQUIRE(r.ok());
      const auto& d = r.value();
      const int n = d.model.n;
      // Independently of the design's own figure: eig(Ad - Bd K) on the model's states.
      Eigen::MatrixXd Acl = d.model.Ad.topLeftCorner(n, n);
      Eigen::RowVectorXd K(n);
      K.head(n - 1) = d.params.K.head(n - 1);
      K[n - 1] = d.params.K[6];
      Acl -= d.model.Bd.head(n) * K;
      const double rho =
          Eigen::EigenSolver<Eigen::MatrixXd>(Acl).eigenvalues().cwiseAbs().maxCoeff();
      CHECK(rho < 1.0);
      CHECK(rho == Approx(d.spectral_radius).epsilon(1e-9));
      // The slowest pole is the glide's slow speed mode near -0.025 1/s, which the pitch law
      // hardly moves: exp(-0.025 T).
      CHECK(rho == Approx(std::exp(-0.025 * T)).epsilon(2e-3));
      // The held model has no mass states: no gain on them.
      if (mass == MassModel::held) CHECK(d.params.K.segment<2>(4).isZero());
      // Pitch error feeds back with the sign that corrects it (nose too high: mass forward).
      CHECK(d.params.K[0] < 0);
      CHECK(d.params.K[6] < 0);
    }
  }
}

TEST_CASE("LQI: a pitch step on the linear sampled plant, zero steady-state error", "[lqi]") {
  // Settling (2 % of a 1 deg step) measured with these weights: 4.25 / 5 / 16 / 24 s (command
  // filter), 2.5 / 5 / 16 / 24 s (held).
  struct Case {
    double T, settle_max;
  };
  for (const MassModel mass : {MassModel::command_filter, MassModel::held}) {
    for (const Case c : {Case{0.25, 6.0}, Case{1.0, 8.0}, Case{4.0, 20.0}, Case{8.0, 32.0}}) {
      CAPTURE(c.T, int(mass));
      const auto r = design_lqi<double>(design_at(c.T, mass));
      REQUIRE(r.ok());
      const Step s = step_response(r.value(), 1 * deg, 400);
      CHECK(s.settle <= c.settle_max);
      CHECK(s.final_error < 1e-9 * deg);
      CHECK_FALSE(s.at_rail);
      // A constant moment the model does not know (the mass 2 mm off its command): the
      // integrator still takes the pitch error to zero.
      const Step o = step_response(r.value(), 1 * deg, 600, 2e-3);
      CHECK(o.final_error < 1e-8 * deg);
    }
  }
}

TEST_CASE("LQI: anti-windup at the rail", "[lqi]") {
  SECTION("the integral is frozen while pushing into the rail, free when leaving it") {
    LqiPitchParams<double> p;
    p.T = 2.0;
    p.K[6] = -0.01;  // r_c = -K_q q = 0.01 q
    p.r_p1_max = 0.02;
    auto c = LqiPitchController<double>::create(p).value();
    GliderState<double> x = GliderState<double>::Zero();
    PitchReference<double> ref;
    x[state::theta] = 0.5;  // e = 0.5: q grows by 1 per update, r_c by 0.01 m
    LqiSample<double> s{};
    for (int k = 0; k < 10; ++k)
      s = c.update(x, ref);
    // q = 0, 1, 2 reach r_c = 0, 0.01, 0.02; from there it is at the rail and frozen.
    CHECK(s.r_c == 0.02);
    CHECK(s.at_rail);
    CHECK_FALSE(s.integrating);
    CHECK(c.integral() == Approx(3.0));
    x[state::theta] = -0.5;  // the error turns: the integral comes off at once
    s = c.update(x, ref);
    CHECK(s.integrating);
    CHECK(c.integral() == Approx(2.0));
    CHECK(c.update(x, ref).r_c == Approx(0.02));
    CHECK(c.update(x, ref).r_c == Approx(0.01));
  }
  SECTION("a large step on a short rail settles without the windup overshoot") {
    const auto r = design_lqi<double>(design_at(1.0, MassModel::command_filter));
    REQUIRE(r.ok());
    // 20 deg with a rail 3 mm either side of the trim position (the trim is at -19.8 mm).
    const double rail = std::abs(r.value().model.trim.r_p1) + 3e-3;
    const Step s = step_response(r.value(), 2 * deg, 600, 0, rail);
    CHECK(s.at_rail);
    CHECK(s.final_error < 1e-8 * deg);
    CHECK(s.overshoot < 0.8);
  }
}

TEST_CASE("LQI: a servo drive's reach per cycle", "[lqi]") {
  LqiPitchParams<double> p;
  p.T = 4.0;
  p.K[6] = -0.01;  // r_c = 0.01 q
  p.r_p1_max = 0.025;
  p.drive_reach = 0.004;  // 1 mm/s over the 4 s cycle
  auto c = LqiPitchController<double>::create(p).value();
  GliderState<double> x = GliderState<double>::Zero();
  const PitchReference<double> ref;
  x[state::theta] = 0.25;  // q grows by 1 per update, the unclamped command by 10 mm
  LqiSample<double> s = c.update(x, ref);  // q was 0: r_c = 0, then q = 1
  CHECK(s.r_c == 0.0);
  CHECK(c.integral() == Approx(1.0));
  s = c.update(x, ref);  // asks 10 mm, the drive reaches 4 mm from the mass at 0
  CHECK(s.r_c == Approx(0.004));
  CHECK(s.at_rail);
  CHECK_FALSE(s.integrating);  // frozen: integrating would push further out of reach
  CHECK(c.integral() == Approx(1.0));
  x[state::r_p1] = 0.004;  // the drive arrived: the window moves with the mass
  s = c.update(x, ref);
  CHECK(s.r_c == Approx(0.008));
  CHECK_FALSE(s.integrating);
  x[state::r_p1] = 0.023;  // far ahead of the 10 mm asked: the reach holds it at 19 mm
  s = c.update(x, ref);
  CHECK(s.r_c == Approx(0.019));
  CHECK(s.integrating);  // the increment pulls the command towards the window
  CHECK(c.update(x, ref).r_c == Approx(0.02));  // q = 2: within reach and rail
  s = c.update(x, ref);                         // q = 3 asks 30 mm: the rail binds first
  CHECK(s.r_c == Approx(0.025));
  CHECK_FALSE(s.integrating);
  x[state::theta] = -0.25;  // the error turns: integrating pulls the command back in
  CHECK(c.update(x, ref).integrating);
  p.drive_reach = -1e-3;
  CHECK(std::string(p.validate().error().field) == "drive_reach");
}

TEST_CASE("LQI: the integrator's dead zone", "[lqi]") {
  LqiPitchParams<double> p;
  p.T = 4.0;
  p.K[6] = -0.01;
  p.integral_dead_zone = 0.25 * deg;
  auto c = LqiPitchController<double>::create(p).value();
  GliderState<double> x = GliderState<double>::Zero();
  const PitchReference<double> ref;
  x[state::theta] = 0.2 * deg;
  CHECK_FALSE(c.update(x, ref).integrating);
  CHECK(c.integral() == 0.0);
  x[state::theta] = 0.3 * deg;
  CHECK(c.update(x, ref).integrating);
  CHECK(c.integral() == Approx(4.0 * 0.3 * deg));
}

TEST_CASE("LQI: refused input, parameters and designs", "[lqi]") {
  const auto r = design_lqi<double>(design_at(1.0, MassModel::command_filter));
  REQUIRE(r.ok());
  auto c = LqiPitchController<double>::create(r.value().params).value();
  const Trim<double> t = climb();
  PitchReference<double> ref;
  ref.theta_d = t.theta + 1 * deg;
  GliderState<double> x = t.state();
  const LqiSample<double> good = c.update(x, ref);
  const double q = c.integral();
  x[state::v3] = std::nan("");
  const LqiSample<double> bad = c.update(x, ref);
  CHECK(bad.held);
  CHECK(bad.fault);
  CHECK(bad.r_c == good.r_c);
  CHECK(c.integral() == q);
  x = t.state();
  const LqiSample<double> after = c.update(x, ref);
  CHECK_FALSE(after.held);
  CHECK(after.fault);  // sticky
  c.reset();
  CHECK_FALSE(c.fault());
  CHECK(c.integral() == 0.0);

  LqiPitchParams<double> p = r.value().params;
  p.T = 0;
  CHECK(std::string(LqiPitchController<double>::create(p).error().field) == "T");
  p = r.value().params;
  p.K[2] = std::nan("");
  CHECK(std::string(p.validate().error().field) == "K");
  p = r.value().params;
  p.r_p1_max = 0.01;  // the trim (-19.8 mm) is off this rail
  CHECK(std::string(p.validate().error().field) == "r_p1_trim");
  p = r.value().params;
  p.integral_dead_zone = -1;
  CHECK(std::string(p.validate().error().field) == "integral_dead_zone");

  LqiDesign d = design_at(1.0, MassModel::held);
  d.r = 0;
  CHECK(std::string(design_lqi<double>(d).error().field) == "r");
  d = design_at(1.0, MassModel::held);
  d.q_integral = 0;
  CHECK(std::string(design_lqi<double>(d).error().field) == "q_integral");
  d = design_at(1.0, MassModel::held);
  d.T = -1;
  CHECK(std::string(design_lqi<double>(d).error().field) == "T");
}

TEST_CASE("LQI: bumpless start at the mass position", "[lqi]") {
  const auto r = design_lqi<double>(design_at(4.0, MassModel::command_filter));
  REQUIRE(r.ok());
  auto c = LqiPitchController<double>::create(r.value().params).value();
  const Trim<double> t = climb();
  GliderState<double> x = t.state();
  x[state::theta] -= 3 * deg;  // taking over 3 deg below the reference, mass 4 mm forward
  x[state::r_p1] += 4e-3;
  PitchReference<double> ref;
  ref.theta_d = t.theta;
  REQUIRE(c.bumpless_start(x, ref).ok());
  CHECK(c.update(x, ref).r_c == Approx(x[state::r_p1]).margin(1e-12));
  x[state::omega2] = std::nan("");
  const double q = c.integral();
  CHECK_FALSE(c.bumpless_start(x, ref).ok());
  CHECK(c.integral() == q);
}

TEST_CASE("LQI: float and double", "[lqi]") {
  for (const double T : {1.0, 4.0}) {
    const auto rd = design_lqi<double>(design_at(T, MassModel::command_filter));
    const auto rf = design_lqi<float>(design_at(T, MassModel::command_filter));
    REQUIRE(rd.ok());
    REQUIRE(rf.ok());
    CHECK((rf.value().params.K.cast<double>() - rd.value().params.K).cwiseAbs().maxCoeff() <
          1e-6 * rd.value().params.K.cwiseAbs().maxCoeff());
    const Step sd = step_response(rd.value(), 1 * deg, 200);
    const Step sf = step_response(rf.value(), 1 * deg, 200);
    CHECK(std::abs(sf.settle - sd.settle) <= T);
    CHECK(sf.final_error < 1e-5 * deg + 1e-6);  // float's resolution of theta near 0.4 rad
  }
}

}  // namespace test_lqi_pitch

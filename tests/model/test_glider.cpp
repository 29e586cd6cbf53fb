// SPDX-License-Identifier: MIT
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "aug/model/flow_anchor.hpp"
#include "aug/model/glider.hpp"
#include "aug/model/trim.hpp"
#include "random_states.hpp"

using aug::GliderModel;
using aug::GliderState;
namespace st = aug::state;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The 3x3 inertia system of docs/model.md, solved numerically.
Eigen::Vector3d solve_inertia_system(const GliderModel<double>& m, const GliderState<double>& x,
                                     double w1) {
  const auto& p = m.parameters();
  const auto f = m.body_forces(x);
  const double mp = p.m_p, r1 = x[st::r_p1], r3 = p.r_p3, om = x[st::omega2];
  const double r1d = x[st::r_p1_dot];
  Eigen::Matrix3d M;
  M << p.J2 + mp * (r1 * r1 + r3 * r3), mp * r3, -mp * r1,  //
      mp * r3, m.m1(x) + mp, 0,                             //
      -mp * r1, 0, m.m3(x) + mp;
  const Eigen::Vector3d rhs(f.Y - mp * r3 * w1 - mp * r1 * r1d * om, f.X1 - mp * w1,
                            f.X3 + mp * r1d * om);
  return M.ldlt().solve(rhs);
}

// Leonard & Graver's momentum-input form: accelerations for given u1 = P_p1_dot, u3 = P_p3_dot.
Eigen::Vector3d momentum_form(const GliderModel<double>& m, const GliderState<double>& x, double u1,
                              double u3) {
  const auto& p = m.parameters();
  const auto f = m.body_forces(x);
  return {(f.Y - p.r_p3 * u1 + x[st::r_p1] * u3) / p.J2, (f.X1 - u1) / m.m1(x),
          (f.X3 - u3) / m.m3(x)};
}
}  // namespace

TEST_CASE("closed-form accelerations equal the 3x3 solve and the momentum form", "[model]") {
  const GliderModel<double> m;
  aug::test::RandomStates rnd;
  const double mp = m.parameters().m_p, r3 = m.parameters().r_p3;
  for (int k = 0; k < 500; ++k) {
    const GliderState<double> x = rnd.state();
    const double w1 = rnd.uniform(-5, 5);
    const auto acc = m.accelerations(x, w1);
    const Eigen::Vector3d closed(acc.omega2_dot, acc.v1_dot, acc.v3_dot);

    const Eigen::Vector3d solved = solve_inertia_system(m, x, w1);
    CHECK((closed - solved).cwiseAbs().maxCoeff() < 1e-12);

    // Momentum inputs that produce the mass acceleration w1 (docs/model.md).
    const double u1 = mp * (acc.v1_dot + w1 + r3 * acc.omega2_dot);
    const double u3 =
        mp * (acc.v3_dot - x[st::r_p1_dot] * x[st::omega2] - x[st::r_p1] * acc.omega2_dot);
    const Eigen::Vector3d momentum = momentum_form(m, x, u1, u3);
    CHECK((closed - momentum).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("pitch split: omega2_dot = f1 - g1 w1 with g1 > 0", "[model]") {
  const GliderModel<double> m;
  aug::test::RandomStates rnd;
  for (int k = 0; k < 200; ++k) {
    const GliderState<double> x = rnd.state();
    const double w1 = rnd.uniform(-20, 20);
    const auto split = m.pitch_split(x);
    CHECK(split.g1 > 0);
    CHECK(m.accelerations(x, w1).omega2_dot == Approx(split.f1 - split.g1 * w1).margin(1e-12));
  }
  // Reference value quoted in docs: about 0.0313 at trim.
  const auto trim = aug::compute_trim(m.parameters(), 25 * kDeg, 0.3).value();
  CHECK(m.pitch_split(trim.state()).g1 == Approx(0.0313).epsilon(0.01));
}

TEST_CASE("derivative: kinematics and actuator integrators", "[model]") {
  const GliderModel<double> m;
  aug::test::RandomStates rnd;
  const GliderState<double> x = rnd.state();
  const aug::GliderInput<double> u(1.5, -0.02);
  const auto dx = m.derivative(0.0, x, u);
  const double th = x[st::theta], v1 = x[st::v1], v3 = x[st::v3];
  CHECK(dx[st::theta] == x[st::omega2]);
  CHECK(dx[st::r_p1] == x[st::r_p1_dot]);
  CHECK(dx[st::r_p1_dot] == 1.5);
  CHECK(dx[st::m_b] == -0.02);
  CHECK(dx[st::x] == Approx(v1 * std::cos(th) + v3 * std::sin(th)));
  CHECK(dx[st::z] == Approx(-v1 * std::sin(th) + v3 * std::cos(th)));
  // Outputs.
  CHECK(m.m_em(x) == Approx(40 + 9 + x[st::m_b] - 50));
  CHECK(GliderModel<double>::alpha(x) == Approx(std::atan2(v3, v1)));
  CHECK(GliderModel<double>::xi(x) == Approx(th - std::atan2(v3, v1)));
  CHECK(GliderModel<double>::speed(x) == Approx(std::sqrt(v1 * v1 + v3 * v3)));
}

TEST_CASE("flow(): one state's trigonometry, shared by the forces and the kinematics", "[model]") {
  // derivative() and body_forces() evaluate sin/cos(theta), atan2 and the speed once (flow());
  // the precomputed overloads must be the same functions, bit for bit, in still and moving water.
  const GliderModel<double> m;
  aug::test::RandomStates rnd;
  for (int k = 0; k < 200; ++k) {
    const GliderState<double> x = rnd.state();
    aug::WaterVelocity<double> w;
    if (k % 2) w = {rnd.uniform(-0.3, 0.3), rnd.uniform(-0.05, 0.05), 0.01, -0.02};
    const auto fl = GliderModel<double>::flow(x, w);
    const double th = x[st::theta], u1 = x[st::v1] - w.u1, u3 = x[st::v3] - w.u3;
    CHECK(fl.st == std::sin(th));
    CHECK(fl.ct == std::cos(th));
    CHECK(fl.alpha == std::atan2(u3, u1));
    CHECK(fl.V == Approx(std::hypot(u1, u3)).epsilon(1e-15));
    const auto f = m.body_forces(x, w), g = m.body_forces(x, w, fl);
    CHECK((f.X1 == g.X1 && f.X3 == g.X3 && f.Y == g.Y));
    const double w1 = rnd.uniform(-2, 2);
    const auto a = m.accelerations(x, w1, w), b = m.accelerations(x, w1, g);
    CHECK((a.omega2_dot == b.omega2_dot && a.v1_dot == b.v1_dot && a.v3_dot == b.v3_dot));
    const auto dx = m.derivative(0.0, x, aug::GliderInput<double>(w1, 0.0), w);
    CHECK(dx[st::omega2] == a.omega2_dot);
    CHECK(dx[st::x] == x[st::v1] * std::cos(th) + x[st::v3] * std::sin(th));
    CHECK(dx[st::z] == -x[st::v1] * std::sin(th) + x[st::v3] * std::cos(th));
  }
  // At rest the flow angle is zero and the forces finite.
  const auto rest = GliderModel<double>::flow(GliderState<double>::Zero());
  CHECK((rest.V == 0 && rest.alpha == 0));
}

TEST_CASE("flow_near() and FlowAnchor: nearby states' flow without libm, within 3 ulp", "[model]") {
  // An RK4 stage, or the next few samples, are within omega dt of a state: their sin/cos(theta)
  // and alpha follow from its flow by angle addition and the velocity's turn.
  using Model = GliderModel<double>;
  aug::test::RandomStates rnd;
  // Distance in ulps of the largest magnitude of the two and the anchor's value c: an angle that
  // crosses zero (an update alpha0 + turn) keeps the anchor's absolute rounding.
  const auto ulps = [](double a, double b, double c) {
    const double scale = std::max({std::abs(a), std::abs(b), std::abs(c)});
    return a == b ? 0.0 : std::abs(a - b) / (std::nextafter(scale, 2 * scale + 1) - scale);
  };
  double worst_trig = 0, worst_alpha = 0;
  for (int k = 0; k < 20000; ++k) {
    const GliderState<double> x0 = rnd.state();
    const auto f0 = Model::flow(x0);
    aug::Flow<double> same{};  // at the anchor itself: the anchor's flow, bit for bit
    REQUIRE(Model::flow_near(x0[st::theta], f0, x0, same));
    CHECK((same.st == f0.st && same.ct == f0.ct && same.alpha == f0.alpha && same.V == f0.V));
    // An RK4 stage away (1 ms, and up to 10 times that: |d theta| <= 5 mrad, past the 1 mrad
    // reach).
    GliderState<double> x = x0;
    const double h = rnd.uniform(0, 1e-3) * (k % 4 == 0 ? 10 : 1);
    x[st::theta] += h * x0[st::omega2];
    x[st::v1] += h * rnd.uniform(-0.5, 0.5);
    x[st::v3] += h * rnd.uniform(-0.5, 0.5);
    aug::Flow<double> f{};
    const auto exact = Model::flow(x);
    if (!Model::flow_near(x0[st::theta], f0, x, f)) {
      // Refused only when it is far: the pitch or the velocity's direction moved by > 1 mrad.
      CHECK(std::max(std::abs(x[st::theta] - x0[st::theta]), std::abs(exact.alpha - f0.alpha)) >
            0.99e-3);
      continue;
    }
    worst_trig = std::max({worst_trig, ulps(f.st, exact.st, f0.st), ulps(f.ct, exact.ct, f0.ct)});
    worst_alpha = std::max(worst_alpha, ulps(f.alpha, exact.alpha, f0.alpha));
    CHECK((f.u1 == exact.u1 && f.u3 == exact.u3 && f.V2 == exact.V2 && f.V == exact.V));
  }
  CHECK(worst_trig <= 3);  // measured 3 over 200,000 states (libm's own: within 1 ulp)
  CHECK(worst_alpha <= 3);
  // Refused: too large a pitch change, a reversed flow.
  const GliderState<double> x0 = rnd.state();
  const auto f0 = Model::flow(x0);
  aug::Flow<double> out{};
  GliderState<double> far = x0;
  far[st::theta] += 2e-3;
  CHECK_FALSE(Model::flow_near(x0[st::theta], f0, far, out));
  GliderState<double> back = x0;
  back[st::v1] = -x0[st::v1];
  CHECK_FALSE(Model::flow_near(x0[st::theta], f0, back, out));

  // FlowAnchor over a trajectory: within 3 ulp throughout (every value one step from libm's),
  // and a jump is libm's own value (it becomes the anchor).
  aug::FlowAnchor<double> anchor;
  GliderState<double> x = x0;
  double worst = 0;
  for (int k = 0; k < 5000; ++k) {
    x[st::theta] += 1e-4 * std::sin(1e-3 * k);
    x[st::v1] += 1e-6;
    x[st::v3] -= 1e-6;
    const auto a = anchor.flow(x), e = Model::flow(x);
    worst = std::max({worst, ulps(a.st, e.st, 1.0), ulps(a.ct, e.ct, 1.0),
                      ulps(a.alpha, e.alpha, std::abs(a.alpha) + 1e-3)});
  }
  CHECK(worst <= 3);
  x[st::theta] += 0.1;
  const auto jump = anchor.flow(x), e = Model::flow(x);
  CHECK((jump.st == e.st && jump.ct == e.ct && jump.alpha == e.alpha));
  // A state near the new anchor: flow_near from the jump's flow, bit for bit (the anchor is
  // used, not libm).
  GliderState<double> near = x;
  near[st::theta] += 2e-4;
  near[st::v1] += 1e-5;
  aug::Flow<double> from_anchor{};
  REQUIRE(Model::flow_near(x[st::theta], e, near, from_anchor));
  const auto used = anchor.flow(near);
  CHECK(
      (used.st == from_anchor.st && used.ct == from_anchor.ct && used.alpha == from_anchor.alpha));
  anchor.reset();  // reset: libm again, exactly
  const auto fresh = anchor.flow(near), libm = Model::flow(near);
  CHECK((fresh.st == libm.st && fresh.ct == libm.ct && fresh.alpha == libm.alpha));
}

TEST_CASE("rotational damping opposes omega2", "[model]") {
  const GliderModel<double> m;
  auto x = aug::compute_trim(m.parameters(), -25 * kDeg, 0.3).value().state();
  x[st::omega2] = 0.2;
  CHECK(m.accelerations(x, 0).omega2_dot < 0);
  x[st::omega2] = -0.2;
  CHECK(m.accelerations(x, 0).omega2_dot > 0);
}

TEST_CASE("float model agrees with double to about 1e-5", "[model][float]") {
  const GliderModel<double> md;
  const GliderModel<float> mf;
  aug::test::RandomStates rnd;
  for (int k = 0; k < 200; ++k) {
    const GliderState<double> x = rnd.state();
    const aug::GliderInput<double> u(rnd.uniform(-5, 5), rnd.uniform(-0.05, 0.05));
    const auto dd = md.derivative(0.0, x, u);
    const auto df = mf.derivative(0.0f, x.cast<float>(), u.cast<float>());
    const double scale = std::max(1.0, dd.cwiseAbs().maxCoeff());
    CHECK((dd - df.cast<double>()).cwiseAbs().maxCoeff() / scale < 1e-5);
  }
}

TEST_CASE("ballast position r_b: pumping pitches the hull by the static moment",
          "[model][glider][ballast]") {
  aug::GliderParameters<double> p;
  const GliderState<double> x = aug::compute_trim(p, -25 * kDeg, 0.3).value().state();
  // Default r_b = 0: the moment is exactly today's.
  const GliderModel<double> at_cb(p);
  p.r_b = 0.1;  // 0.1 m forward
  const GliderModel<double> fwd(p);
  const double theta = x[st::theta], m_b = x[st::m_b];
  // Hand calculation: Y_b = -m_b g r_b cos(theta) = -1.0473 * 9.81 * 0.1 * cos(-22.98 deg)
  const double Y_b = -m_b * 9.81 * 0.1 * std::cos(theta);
  CHECK(Y_b == Approx(-0.9458).margin(1e-3));
  CHECK(fwd.body_forces(x).Y - at_cb.body_forces(x).Y == Approx(Y_b).margin(1e-12));
  // Pump 50 g in (heavier): the nose goes down, by the moment of 50 g at 0.1 m.
  GliderState<double> heavier = x;
  heavier[st::m_b] += 0.05;
  const double dY = fwd.body_forces(heavier).Y - fwd.body_forces(x).Y -
                    (at_cb.body_forces(heavier).Y - at_cb.body_forces(x).Y);
  CHECK(dY == Approx(-0.05 * 9.81 * 0.1 * std::cos(theta)).margin(1e-12));
  const auto u0 = aug::GliderInput<double>::Zero();
  const double pitch_acc_fwd =
      fwd.derivative(0, heavier, u0)[st::omega2] - fwd.derivative(0, x, u0)[st::omega2];
  const double pitch_acc_cb =
      at_cb.derivative(0, heavier, u0)[st::omega2] - at_cb.derivative(0, x, u0)[st::omega2];
  CHECK(pitch_acc_fwd < pitch_acc_cb - 1e-3);  // nose-down, beyond what the weight alone does
  // Ballast aft (r_b < 0) pitches the other way.
  p.r_b = -0.1;
  const GliderModel<double> aft(p);
  CHECK(aft.body_forces(x).Y - at_cb.body_forces(x).Y == Approx(-Y_b).margin(1e-12));
}

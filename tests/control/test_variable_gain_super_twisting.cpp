// SPDX-License-Identifier: MIT
// Variable-gain super-twisting (Davila, Moreno & Fridman 2010): the gain formulas, the Lyapunov
// condition at random samples, and finite-time convergence with time-varying bounds.

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "aug/control/variable_gain_super_twisting.hpp"
#include "scalar_plant.hpp"

using aug::control::Discretisation;
using aug::control::PerturbationBounds;
using aug::control::phi1;
using aug::control::phi2;
using aug::control::VariableGains;
using aug::control::VariableGainSuperTwisting;
using aug::control::VariableGainSuperTwistingParams;
using aug_test::Rate;
using aug_test::Sine;

namespace {

VariableGainSuperTwistingParams<double> vg_params(double beta, double epsilon, double delta,
                                                  double k3) {
  VariableGainSuperTwistingParams<double> p;
  p.beta = beta;
  p.epsilon = epsilon;
  p.delta = delta;
  p.k3 = k3;
  return p;
}

// P of V = zeta' P zeta.
Eigen::Matrix2d lyapunov_matrix(double beta, double epsilon) {
  Eigen::Matrix2d P;
  P << beta + 4 * epsilon * epsilon, -2 * epsilon, -2 * epsilon, 1.0;
  return P;
}

// dV/dt along s_dot = v + rho1, x2_dot = z_dot + rho2 at zeta = [phi1(s), x2].
double lyapunov_rate(const Eigen::Matrix2d& P, double s, double x2, double k3, double v,
                     double z_dot, double rho1, double rho2) {
  const double dphi1 = 1.0 / (2.0 * std::sqrt(std::abs(s))) + k3;  // s != 0
  const Eigen::Vector2d zeta(phi1(s, k3), x2);
  const Eigen::Vector2d zeta_dot(dphi1 * (v + rho1), z_dot + rho2);
  return 2.0 * zeta.dot(P * zeta_dot);
}

}  // namespace

TEMPLATE_TEST_CASE("VGSTW refuses invalid design constants and bounds, naming them",
                   "[control][vgstw]", float, double) {
  VariableGainSuperTwistingParams<TestType> p;
  p.beta = TestType(1);
  p.epsilon = TestType(0.5);
  p.delta = TestType(0.1);
  REQUIRE(VariableGainSuperTwisting<TestType>::create(p).ok());
  auto field = [&](const VariableGainSuperTwistingParams<TestType>& q) {
    const auto r = VariableGainSuperTwisting<TestType>::create(q);
    REQUIRE_FALSE(r.ok());
    return r.error().field;
  };
  auto q = p;
  q.beta = TestType(0);
  CHECK(std::strcmp(field(q), "beta") == 0);
  q = p;
  q.epsilon = std::numeric_limits<TestType>::quiet_NaN();
  CHECK(std::strcmp(field(q), "epsilon") == 0);
  q = p;
  q.delta = TestType(-2);
  CHECK(std::strcmp(field(q), "delta") == 0);
  CHECK(VariableGainSuperTwisting<TestType>::create(q).error().value == -2.0);
  q = p;
  q.k3 = TestType(-1);
  CHECK(std::strcmp(field(q), "k3") == 0);
  q = p;
  q.bounds.g2 = TestType(-1);
  CHECK(std::strcmp(field(q), "g2") == 0);
  q = p;
  q.bounds.g1 = std::numeric_limits<TestType>::infinity();
  CHECK(std::strcmp(field(q), "g1") == 0);
}

TEST_CASE("VGSTW gain formulas at a hand-computed point", "[control][vgstw]") {
  // beta = 1, epsilon = 1/2, delta = 0.1, g1 = 1, g2 = 2:
  // k1 = 0.1 + (3^2 / 2 + 2 + 0.5 + 2 * 2) / 1 = 11.1,  k2 = 2 + 2 * 0.5 * 11.1 = 13.1
  const auto p = vg_params(1.0, 0.5, 0.1, 0.0);
  const VariableGains<double> k = p.gains({1.0, 2.0});
  CHECK(k.k1 == Approx(11.1));
  CHECK(k.k2 == Approx(13.1));
  // the gains grow with the bounds
  CHECK(p.gains({0.0, 4.0}).k1 > p.gains({0.0, 2.0}).k1);
  CHECK(p.gains({2.0, 2.0}).k2 > p.gains({1.0, 2.0}).k2);
}

TEST_CASE("VGSTW: P is positive definite and dV/dt < 0 at random samples", "[control][vgstw]") {
  std::mt19937 rng(20210817u);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uniform = [&](double a, double b) { return a + (b - a) * u01(rng); };
  int samples = 0;
  double worst = -std::numeric_limits<double>::infinity();  // max of dV/dt / V
  for (int design = 0; design < 200; ++design) {
    const double beta = uniform(0.05, 5.0);
    const double epsilon = uniform(0.02, 2.0);
    const double delta = uniform(0.001, 1.0);
    const double k3 = u01(rng) < 0.3 ? 0.0 : uniform(0.0, 3.0);
    const Eigen::Matrix2d P = lyapunov_matrix(beta, epsilon);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(P);
    REQUIRE(eig.eigenvalues().minCoeff() > 0.0);

    auto params = vg_params(beta, epsilon, delta, k3);
    const auto c = VariableGainSuperTwisting<double>::create(params).value();
    for (int i = 0; i < 200; ++i) {
      const PerturbationBounds<double> b{u01(rng) < 0.2 ? 0.0 : uniform(0.0, 4.0),
                                         uniform(0.0, 6.0)};
      const double s = (u01(rng) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, uniform(-8.0, 2.0));
      const double x2 = uniform(-20.0, 20.0);
      // perturbations anywhere within the bounds, extremes included
      const double a1 = i % 4 == 0 ? 1.0 : (i % 4 == 1 ? -1.0 : uniform(-1.0, 1.0));
      const double a2 = i % 3 == 0 ? -1.0 : (i % 3 == 1 ? 1.0 : uniform(-1.0, 1.0));
      const double rho1 = a1 * b.g1 * std::abs(phi1(s, k3));
      const double rho2 = a2 * b.g2 * std::abs(phi2(s, k3));
      const auto d = c.continuous(s, x2, b);
      REQUIRE(d.valid);
      const double dV = lyapunov_rate(P, s, x2, k3, d.v, d.z_dot, rho1, rho2);
      const Eigen::Vector2d zeta(phi1(s, k3), x2);
      const double V = zeta.dot(P * zeta);
      worst = std::max(worst, dV / V);
      REQUIRE(dV < 0.0);
      ++samples;
    }
  }
  INFO("largest dV/dt / V over " << samples << " samples: " << worst);
  CHECK(samples == 40000);
  CHECK(worst < 0.0);
}

TEST_CASE("The Lyapunov check detects gains that are too small", "[control][vgstw]") {
  // Same structure, k1 at a tenth of the formula (k2 = beta + 4 eps^2 + 2 eps k1 kept): some
  // perturbation within the bounds makes V grow, so the previous test is not vacuous.
  const double beta = 1.0;
  const double epsilon = 0.5;
  const auto p = vg_params(beta, epsilon, 0.1, 0.0);
  const Eigen::Matrix2d P = lyapunov_matrix(beta, epsilon);
  const PerturbationBounds<double> b{1.0, 2.0};
  const double k1 = 0.1 * p.gains(b).k1;
  const double k2 = beta + 4 * epsilon * epsilon + 2 * epsilon * k1;
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  bool violated = false;
  for (int i = 0; i < 20000 && !violated; ++i) {
    const double s = u(rng) * 2.0;
    const double x2 = u(rng) * 3.0;
    const double v = -k1 * phi1(s) + x2;
    const double z_dot = -k2 * phi2(s);
    const double rho1 = b.g1 * std::abs(phi1(s)) * (u(rng) > 0 ? 1 : -1);
    const double rho2 = b.g2 * std::abs(phi2(s)) * (u(rng) > 0 ? 1 : -1);
    violated = lyapunov_rate(P, s, x2, 0.0, v, z_dot, rho1, rho2) > 0.0;
  }
  CHECK(violated);
}

TEST_CASE("VGSTW: gains are evaluated every update, and z integrates k2(t,x) phi2(s)",
          "[control][vgstw]") {
  auto c = VariableGainSuperTwisting<double>::create(vg_params(1.0, 0.5, 0.1, 0.3)).value();
  const PerturbationBounds<double> low{0.0, 1.0};
  const PerturbationBounds<double> high{0.5, 5.0};
  const double s = 0.04;
  const double h = 0.01;
  const double v1 = c.update(s, h, low);
  const auto k_low = c.params().gains(low);
  CHECK(c.gains().k1 == Approx(k_low.k1));
  CHECK(v1 == Approx(-k_low.k1 * phi1(s, 0.3)));
  CHECK(c.z() == Approx(-h * k_low.k2 * phi2(s, 0.3)));
  const double z1 = c.z();
  const double v2 = c.update(s, h, high);
  const auto k_high = c.params().gains(high);
  CHECK(c.gains().k2 == Approx(k_high.k2));
  CHECK(v2 == Approx(-k_high.k1 * phi1(s, 0.3) + z1));
  CHECK(c.z() == Approx(z1 - h * k_high.k2 * phi2(s, 0.3)));
}

TEST_CASE("VGSTW, continuous form: finite-time convergence with time-varying bounds",
          "[control][vgstw]") {
  // s_dot = v + d(t) + rho1, d = 0.5 sin 2t, rho1 = 0.5 sin(3t) phi1(s):
  // g1 = 0.5, g2(t) = 2 |d_dot(t)| + 0.1 (tight, time-varying).
  const Sine<double> d;
  const double k3 = 0.5;
  auto params = vg_params(1.0, 0.5, 0.1, k3);
  const auto c = VariableGainSuperTwisting<double>::create(params).value();
  auto bounds = [&](double t) {
    return PerturbationBounds<double>{0.5, 2 * std::abs(d.rate(t)) + 0.1};
  };
  const auto r = aug_test::run_continuous(
      [&](double t, double s, double z) {
        const auto k = c.continuous(s, z, bounds(t));
        return Rate<double>{k.v + d(t) + 0.5 * std::sin(3 * t) * phi1(s, k3), k.z_dot};
      },
      3.0, 0.0, 1e-4, 15.0, 8.0, 1e-6);
  INFO("last time |s| > 1e-6: " << r.last_above_tol << " s, band after 8 s: " << r.band);
  REQUIRE(r.finite);
  CHECK(r.last_above_tol < 5.0);
  CHECK(r.band < 1e-6);
}

TEST_CASE("VGSTW, sampled: both discretisations converge", "[control][vgstw]") {
  const Sine<double> d;
  for (const auto disc : {Discretisation::explicit_euler, Discretisation::implicit}) {
    auto params = vg_params(1.0, 0.5, 0.1, 0.5);
    params.discretisation = disc;
    auto c = VariableGainSuperTwisting<double>::create(params).value();
    const double h = 0.001;
    double t = 0.0;
    const auto r = aug_test::run_sampled(
        [&](double s, double dt) {
          const double v = c.update(s, dt, {0.0, 2 * std::abs(d.rate(t)) + 0.1});
          t += dt;
          return v;
        },
        [&] { return c.z(); }, 3.0, h, 15.0, 8.0, 1e-3, d);
    INFO("discretisation " << static_cast<int>(disc) << ": band " << r.band);
    REQUIRE(r.finite);
    CHECK(r.last_above_tol < 5.0);
    CHECK(r.band < 1.2 * h * d.A);
    CHECK_FALSE(c.fault());
  }
}

// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>

#include "aug/model/glider.hpp"
#include "aug/model/prescribed_pitch.hpp"
#include "random_states.hpp"

namespace st = aug::state;

TEST_CASE("the prescribed-pitch rows are GliderModel's translational equations",
          "[model][prescribed_pitch]") {
  // Imposing the omega2_dot the full model computes must give back its v1_dot and v3_dot: the
  // flight model is the same 3x3 system with the pitch row replaced by the measured pitch.
  const aug::GliderModel<double> m;
  aug::test::RandomStates rs;
  for (int k = 0; k < 500; ++k) {
    const auto x = rs.state();
    const double w1 = rs.uniform(-0.05, 0.05);
    const aug::WaterVelocity<double> water{rs.uniform(-0.05, 0.05), rs.uniform(-0.05, 0.05)};
    const auto acc = m.accelerations(x, w1, water);
    const auto r = aug::prescribed_pitch_rates(m, x, acc.omega2_dot, w1, water);
    const auto dx = m.derivative(0.0, x, aug::GliderInput<double>(w1, 0.0), water);
    CHECK(r.v1_dot == Approx(acc.v1_dot).margin(1e-12));
    CHECK(r.v3_dot == Approx(acc.v3_dot).margin(1e-12));
    CHECK(r.x_dot == Approx(dx[st::x]).margin(1e-14));
    CHECK(r.z_dot == Approx(dx[st::z]).margin(1e-14));
  }
}

TEST_CASE("a pitch acceleration pushes the hull along the moving mass's offset",
          "[model][prescribed_pitch]") {
  // (m1 + m_p) v1_dot = X1 - m_p r_p3 omega2_dot: the imposed omega2_dot enters with -m_p r_p3.
  const aug::GliderModel<double> m;
  aug::GliderState<double> x = aug::GliderState<double>::Zero();
  x[st::v1] = 0.3;
  x[st::m_b] = 1;
  const auto a = aug::prescribed_pitch_rates(m, x, 0.0);
  const auto b = aug::prescribed_pitch_rates(m, x, 1.0);
  const auto& p = m.parameters();
  CHECK(b.v1_dot - a.v1_dot == Approx(-p.m_p * p.r_p3 / (m.m1(x) + p.m_p)).epsilon(1e-12));
  CHECK(b.v3_dot == Approx(a.v3_dot).margin(1e-15));  // r_p1 = 0: no vertical coupling
}

TEST_CASE("the prescribed-pitch rows in float", "[model][prescribed_pitch][float]") {
  const aug::GliderModel<float> m;
  aug::GliderState<float> x = aug::GliderState<float>::Zero();
  x[st::theta] = -0.4f;
  x[st::v1] = 0.3f;
  x[st::v3] = 0.01f;
  x[st::m_b] = 1.0f;
  const auto acc = m.accelerations(x, 0.0f);
  const auto r = aug::prescribed_pitch_rates(m, x, acc.omega2_dot);
  CHECK(r.v1_dot == Approx(acc.v1_dot).margin(1e-5));
  CHECK(r.v3_dot == Approx(acc.v3_dot).margin(1e-5));
}

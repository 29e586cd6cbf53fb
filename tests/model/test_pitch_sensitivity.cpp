// SPDX-License-Identifier: MIT
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "aug/model/glider.hpp"
#include "aug/model/pitch_sensitivity.hpp"
#include "random_states.hpp"

using aug::GliderModel;
using aug::GliderState;
namespace st = aug::state;

namespace {
// Central difference of omega2_dot(w1 = 0) in r_p1 with step h.
template <class Scalar>
Scalar central_D(const GliderModel<Scalar>& m, const GliderState<Scalar>& x, Scalar h) {
  GliderState<Scalar> xp = x, xm = x;
  xp[st::r_p1] += h;
  xm[st::r_p1] -= h;
  return (m.accelerations(xp, Scalar(0)).omega2_dot - m.accelerations(xm, Scalar(0)).omega2_dot) /
         (Scalar(2) * h);
}
}  // namespace

TEST_CASE("closed-form D equals the finite difference over random states and m_df",
          "[model][pitch_sensitivity]") {
  aug::test::RandomStates rnd;
  double worst_D = 0, worst_acc = 0, worst_g1 = 0;
  for (int k = 0; k < 2000; ++k) {
    aug::GliderParameters<double> p;
    // The ocean changes the displaced mass the plant sees (density, compressibility): +-3 %.
    p.m_df = p.m_df * rnd.uniform(0.97, 1.03);
    const GliderModel<double> m(p);
    const GliderState<double> x = rnd.state();
    const auto ps = aug::pitch_sensitivity(m, x);
    const double fd = central_D(m, x, 1e-5);
    worst_D = std::max(worst_D, std::abs(ps.D - fd) / std::abs(fd));
    const double acc = m.accelerations(x, 0.0).omega2_dot;
    worst_acc = std::max(worst_acc, std::abs(ps.omega2_dot - acc) / (1 + std::abs(acc)));
    const auto split = m.pitch_split(x);
    worst_g1 = std::max(worst_g1, std::abs(ps.g1 - split.g1) / split.g1);
    REQUIRE(ps.D < 0);  // the gravity moment: the mass forward pitches the nose down
  }
  CHECK(worst_D < 1e-7);
  CHECK(worst_acc < 1e-13);
  CHECK(worst_g1 < 1e-13);
}

TEST_CASE("closed-form D: a wrong derivative would be caught (the r_p1 terms matter)",
          "[model][pitch_sensitivity]") {
  // At a state with pitch rate and an off-centre mass every r_p1-dependent term is non-zero:
  // dropping the determinant's r_p1^2 term alone moves D by more than the tolerance above.
  const GliderModel<double> m;
  GliderState<double> x = GliderState<double>::Zero();
  x[st::theta] = -0.4;
  x[st::omega2] = 0.3;
  x[st::v1] = 0.4;
  x[st::v3] = 0.02;
  x[st::r_p1] = 0.08;
  x[st::r_p1_dot] = 0.05;
  x[st::m_b] = 1.0;
  const auto ps = aug::pitch_sensitivity(m, x);
  const double fd = central_D(m, x, 1e-5);
  CHECK(std::abs(ps.D - fd) < 1e-7 * std::abs(fd));
  const double without_da =
      (ps.D * m.determinant(x) + ps.omega2_dot * 2 * m.parameters().m_p * m.m3(x) *
                                     (m.parameters().m_p + m.m1(x)) * x[st::r_p1]) /
      m.determinant(x);
  CHECK(std::abs(without_da - fd) > 1e-4 * std::abs(fd));
}

TEST_CASE("closed-form D in float agrees with double", "[model][pitch_sensitivity]") {
  aug::test::RandomStates rnd;
  const GliderModel<double> md;
  const GliderModel<float> mf;
  for (int k = 0; k < 500; ++k) {
    const GliderState<double> x = rnd.state();
    const auto d = aug::pitch_sensitivity(md, x);
    const auto f = aug::pitch_sensitivity(mf, GliderState<float>(x.cast<float>()));
    CHECK(std::abs(f.D - d.D) < 1e-4 * std::abs(d.D));
    CHECK(std::abs(f.g1 - d.g1) < 1e-4 * d.g1);
    CHECK(std::abs(f.omega2_dot - d.omega2_dot) < 1e-3 * (1 + std::abs(d.omega2_dot)));
  }
}

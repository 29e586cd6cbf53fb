// SPDX-License-Identifier: MIT
// Generalised super-twisting with constant gains (the paper's "VGSTW" of Table 3).

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>

#include "aug/control/generalized_super_twisting.hpp"
#include "aug/control/super_twisting.hpp"
#include "scalar_plant.hpp"

using aug::control::Discretisation;
using aug::control::GeneralizedSuperTwisting;
using aug::control::GeneralizedSuperTwistingParams;
using aug::control::phi1;
using aug::control::phi2;
using aug::control::SuperTwisting;
using aug_test::Rate;
using aug_test::Sine;

namespace {

GeneralizedSuperTwistingParams<double> gstw_params(double k1, double k2, double k3,
                                                   Discretisation disc) {
  GeneralizedSuperTwistingParams<double> p;
  p.k1 = k1;
  p.k2 = k2;
  p.k3 = k3;
  p.discretisation = disc;
  return p;
}

GeneralizedSuperTwisting<double> make_gstw(double k1, double k2, double k3,
                                           Discretisation disc = Discretisation::explicit_euler) {
  const auto r = GeneralizedSuperTwisting<double>::create(gstw_params(k1, k2, k3, disc));
  REQUIRE(r.ok());
  return r.value();
}

}  // namespace

TEMPLATE_TEST_CASE("GSTW refuses invalid gains and names them", "[control][gstw]", float, double) {
  GeneralizedSuperTwistingParams<TestType> p;
  p.k1 = TestType(9);
  p.k2 = TestType(0.2);
  p.k3 = TestType(-0.01);
  auto r = GeneralizedSuperTwisting<TestType>::create(p);
  REQUIRE_FALSE(r.ok());
  CHECK(std::strcmp(r.error().field, "k3") == 0);
  CHECK(r.error().value == Approx(-0.01));
  p.k3 = TestType(0.01);
  p.k1 = std::numeric_limits<TestType>::infinity();
  CHECK(std::strcmp(GeneralizedSuperTwisting<TestType>::create(p).error().field, "k1") == 0);
  p.k1 = TestType(9);
  p.k2 = TestType(-0.2);
  CHECK(std::strcmp(GeneralizedSuperTwisting<TestType>::create(p).error().field, "k2") == 0);
  p.k2 = TestType(0.2);
  CHECK(GeneralizedSuperTwisting<TestType>::create(p).ok());  // Table 3, nominal pitch gains
}

TEST_CASE("GSTW law: v = -k1 phi1(s) + z, z_dot = -k2 phi2(s)", "[control][gstw]") {
  const auto c = make_gstw(3.0, 4.0, 0.5);
  const double s = 0.36;
  const auto d = c.continuous(s, -0.2);
  CHECK(d.v == Approx(-3.0 * (0.6 + 0.5 * s) - 0.2));
  CHECK(d.z_dot == Approx(-4.0 * (0.5 + 1.5 * 0.5 * 0.6 + 0.25 * s)));
}

TEST_CASE("GSTW with k3 = 0 is the classic STW with k2 / 2", "[control][gstw]") {
  for (const auto disc : {Discretisation::explicit_euler, Discretisation::implicit}) {
    const auto gp = gstw_params(1.5, 2.2, 0.0, disc);
    auto g = GeneralizedSuperTwisting<double>::create(gp).value();
    const auto sp = gp.classic_equivalent();
    CHECK(sp.k2 == Approx(1.1));
    auto c = SuperTwisting<double>::create(sp).value();
    double s_g = 1.0;
    double s_c = 1.0;
    const Sine<double> d;
    for (int k = 0; k < 2000; ++k) {
      const double h = 0.005;
      const double t = k * h;
      const double u_g = g.update(s_g, h);
      const double u_c = c.update(s_c, h);
      REQUIRE(u_g == Approx(u_c).margin(1e-12));
      s_g += h * u_g + d.integral(t, h);
      s_c += h * u_c + d.integral(t, h);
    }
    CHECK(g.z() == Approx(c.z()).margin(1e-12));
  }
}

TEST_CASE("GSTW, continuous form: finite-time convergence under a Lipschitz perturbation",
          "[control][gstw]") {
  const Sine<double> d;  // |d_dot| <= 1, so |rho2| <= 2 |phi2|: k2 / 2 > 1 is needed
  const auto c = make_gstw(3.0, 4.0, 1.0);
  const auto r = aug_test::run_continuous(
      [&](double t, double s, double z) {
        const auto k = c.continuous(s, z);
        return Rate<double>{k.v + d(t), k.z_dot};
      },
      2.0, 0.0, 1e-4, 15.0, 8.0, 1e-6);
  INFO("last time |s| > 1e-6: " << r.last_above_tol << " s, band after 8 s: " << r.band);
  REQUIRE(r.finite);
  CHECK(r.last_above_tol < 5.0);
  CHECK(r.band < 1e-6);
}

TEST_CASE("GSTW, sampled: both discretisations converge to their accuracy floor",
          "[control][gstw]") {
  const Sine<double> d;
  for (const auto disc : {Discretisation::explicit_euler, Discretisation::implicit}) {
    auto c = make_gstw(3.0, 4.0, 1.0, disc);
    const double h = 0.001;
    const auto r = aug_test::run_sampled([&](double s, double dt) { return c.update(s, dt); },
                                         [&] { return c.z(); }, 2.0, h, 15.0, 8.0, 1e-3, d);
    INFO("discretisation " << static_cast<int>(disc) << ": band " << r.band);
    REQUIRE(r.finite);
    CHECK(r.last_above_tol < 5.0);
    CHECK(r.band < 1.2 * h * d.A);                  // explicit: O(h^2); implicit: O(h |d|)
    CHECK(c.z() == Approx(-d(15.0)).margin(0.02));  // z estimates minus the perturbation
  }
}

TEST_CASE("GSTW, implicit step solves the implicit equations (k3 > 0)", "[control][gstw]") {
  const double k1 = 9.0;
  const double k2 = 12.0;
  const double k3 = 0.7;
  const double h = 0.02;
  int dead_zone_cases = 0;
  for (double s : {-3.0, -0.2, -1e-3, 0.0, 1e-4, 0.05, 1.5}) {
    for (double z : {-2.0, -0.01, 0.0, 0.003, 0.8}) {
      auto c = make_gstw(k1, k2, k3, Discretisation::implicit);
      REQUIRE(c.set_z(z).ok());
      const double v = c.update(s, h);
      const double s_next = s + h * v;  // the unperturbed prediction
      if (s_next == Approx(0.0).margin(1e-12)) {
        ++dead_zone_cases;
        // sign(0) is the set [-1, 1]: z+ = z - h k2 phi2(0) with |phi2(0)| <= 1/2
        CHECK(std::abs(c.z() - z) <= 0.5 * h * k2 + 1e-12);
        CHECK(v == Approx(c.z()).margin(1e-12));
      } else {
        CHECK(c.z() == Approx(z - h * k2 * phi2(s_next, k3)).margin(1e-9));
        CHECK(v == Approx(-k1 * phi1(s_next, k3) + c.z()).margin(1e-9));
      }
    }
  }
  CHECK(dead_zone_cases >= 3);
  CHECK(dead_zone_cases < 35);
}

TEST_CASE("GSTW, Table 3 gains raised 100-fold: implicit stays quiet, explicit chatters",
          "[control][gstw][implicit]") {
  const Sine<double> d{0.05, 1.0};
  auto band = [&](double scale, Discretisation disc) {
    auto c = make_gstw(1.8 * scale, 0.008 * scale, 1.0, disc);  // buoyancy gamma21..23
    const auto r = aug_test::run_sampled([&](double s, double dt) { return c.update(s, dt); },
                                         [&] { return c.z(); }, 0.5, 0.01, 60.0, 40.0, 1e-3, d);
    REQUIRE(r.finite);
    return r.band;
  };
  const double explicit_100 = band(100, Discretisation::explicit_euler);
  const double implicit_100 = band(100, Discretisation::implicit);
  INFO("explicit x100 " << explicit_100 << ", implicit x100 " << implicit_100);
  CHECK(implicit_100 < 1.2 * 0.01 * d.A);
  CHECK(explicit_100 > 10 * implicit_100);
}

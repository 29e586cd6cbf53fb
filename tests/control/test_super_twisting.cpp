// SPDX-License-Identifier: MIT
// Classic super-twisting: validation, finite-time convergence, the O(h^2) sampled accuracy of
// explicit Euler, and the implicit closed form of docs/control.md.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>

#include "aug/control/super_twisting.hpp"
#include "scalar_plant.hpp"

using aug::control::Discretisation;
using aug::control::SuperTwisting;
using aug::control::SuperTwistingParams;
using aug_test::Rate;
using aug_test::Sine;

namespace {

SuperTwisting<double> make_stw(double k1, double k2,
                               Discretisation disc = Discretisation::explicit_euler) {
  SuperTwistingParams<double> p;
  p.k1 = k1;
  p.k2 = k2;
  p.discretisation = disc;
  const auto r = SuperTwisting<double>::create(p);
  REQUIRE(r.ok());
  return r.value();
}

// Steady band of the sampled loop s_dot = u + 0.5 sin(2t) (L = 1), max |s| over t in [20, 40].
double sampled_band(double k1, double k2, double h, Discretisation disc) {
  SuperTwisting<double> c = make_stw(k1, k2, disc);
  const auto r =
      aug_test::run_sampled([&](double s, double dt) { return c.update(s, dt); },
                            [&] { return c.z(); }, 1.0, h, 40.0, 20.0, 1e-3, Sine<double>{});
  REQUIRE(r.finite);
  return r.band;
}

}  // namespace

TEMPLATE_TEST_CASE("STW refuses invalid gains and names them", "[control][stw]", float, double) {
  using P = SuperTwistingParams<TestType>;
  P p;
  p.k1 = TestType(-1);
  p.k2 = TestType(1);
  auto r = SuperTwisting<TestType>::create(p);
  REQUIRE_FALSE(r.ok());
  CHECK(std::strcmp(r.error().field, "k1") == 0);
  CHECK(r.error().value == -1.0);

  p.k1 = TestType(1);
  p.k2 = std::numeric_limits<TestType>::quiet_NaN();
  r = SuperTwisting<TestType>::create(p);
  REQUIRE_FALSE(r.ok());
  CHECK(std::strcmp(r.error().field, "k2") == 0);
  CHECK(std::isnan(r.error().value));

  p.k2 = TestType(0);  // zero sign gain cannot reject any perturbation
  CHECK(std::strcmp(SuperTwisting<TestType>::create(p).error().field, "k2") == 0);

  p.k2 = TestType(1);
  CHECK(SuperTwisting<TestType>::create(p).ok());

  const auto levant = P::from_lipschitz_bound(TestType(4));
  REQUIRE(levant.ok());
  CHECK(levant.value().k1 == Approx(3.0));
  CHECK(levant.value().k2 == Approx(4.4));
  CHECK(std::strcmp(P::from_lipschitz_bound(TestType(-1)).error().field, "L") == 0);
}

TEST_CASE("STW law and sign convention: v = -k1 |s|^1/2 sign(s) + z, z_dot = -k2 sign(s)",
          "[control][stw]") {
  const SuperTwisting<double> c = make_stw(2.0, 3.0);
  const auto d = c.continuous(0.25, 0.1);
  CHECK(d.valid);
  CHECK(d.v == Approx(-2.0 * 0.5 + 0.1));
  CHECK(d.z_dot == Approx(-3.0));
  const auto d0 = c.continuous(0.0, 0.1);  // sign(0) = 0
  CHECK(d0.v == Approx(0.1));
  CHECK(d0.z_dot == 0.0);
  const auto dn = c.continuous(-0.04, 0.0);
  CHECK(dn.v == Approx(2.0 * 0.2));
  CHECK(dn.z_dot == Approx(3.0));

  // Explicit Euler: v_k uses z_k, then z_{k+1} = z_k - h k2 sign(s_k).
  SuperTwisting<double> e = make_stw(2.0, 3.0);
  REQUIRE(e.set_z(0.1).ok());
  CHECK(e.update(0.25, 0.01) == Approx(-0.9));
  CHECK(e.z() == Approx(0.1 - 0.03));
}

TEST_CASE("STW, continuous form: finite-time convergence under a Lipschitz perturbation",
          "[control][stw]") {
  const Sine<double> d;  // L = 1
  const auto p = SuperTwistingParams<double>::from_lipschitz_bound(d.lipschitz());
  REQUIRE(p.ok());
  const auto c = SuperTwisting<double>::create(p.value()).value();
  const auto r = aug_test::run_continuous(
      [&](double t, double s, double z) {
        const auto k = c.continuous(s, z);
        return Rate<double>{k.v + d(t), k.z_dot};
      },
      1.0, 0.0, 1e-4, 15.0, 8.0, 1e-6);
  INFO("last time |s| > 1e-6: " << r.last_above_tol << " s, band after 8 s: " << r.band);
  REQUIRE(r.finite);
  CHECK(r.last_above_tol < 5.0);  // reached, and stays, despite the perturbation
  CHECK(r.band < 1e-6);
}

TEST_CASE("STW, unperturbed: reaching time scales with |s0|^(1/2) (finite time, not exponential)",
          "[control][stw]") {
  // The unperturbed STW is homogeneous of degree -1: s0 -> lambda^2 s0 scales time by lambda.
  // An asymptotically (exponentially) stable loop would only add log(100)/rate instead.
  const SuperTwisting<double> c = make_stw(1.5, 1.1);
  auto reach = [&](double s0) {
    const auto r = aug_test::run_continuous(
        [&](double, double s, double z) {
          const auto k = c.continuous(s, z);
          return Rate<double>{k.v, k.z_dot};
        },
        s0, 0.0, 2e-5, 60.0, 60.0, 1e-7);
    REQUIRE(r.finite);
    return r.last_above_tol;
  };
  const double t1 = reach(1.0);
  const double t100 = reach(100.0);
  INFO("reaching time s0 = 1: " << t1 << " s, s0 = 100: " << t100 << " s");
  CHECK(t1 > 0.5);
  CHECK(t100 / t1 == Approx(10.0).epsilon(0.05));
}

TEST_CASE("STW, explicit Euler: sampled accuracy |s| = O(h^2)", "[control][stw][accuracy]") {
  const double h = 0.01;
  const double band_h = sampled_band(1.5, 1.1, h, Discretisation::explicit_euler);
  const double band_h4 = sampled_band(1.5, 1.1, h / 4, Discretisation::explicit_euler);
  const double ratio = band_h / band_h4;
  WARN("explicit STW band: h = " << h << ": " << band_h << ", h/4: " << band_h4 << ", ratio "
                                 << ratio << " (16 for order 2)");
  CHECK(band_h < 10 * h * h);
  CHECK(ratio > 11.0);  // order > 1.73
  CHECK(ratio < 22.0);  // order < 2.23
}

TEST_CASE("STW, implicit step equals the closed form of Brogliato, Polyakov & Efimov",
          "[control][stw][implicit]") {
  const double k1 = 1.7;
  const double k2 = 0.9;
  const double h = 0.05;
  // Reference transcription of docs/control.md, "Discretisation and simulation".
  auto reference = [&](double s, double z, double& v, double& z_next) {
    const double q = s + h * z;
    if (std::abs(q) <= h * h * k2) {
      z_next = -s / h;
      v = -s / h;
    } else {
      const double r = (-h * k1 + std::sqrt(h * h * k1 * k1 + 4 * (std::abs(q) - h * h * k2))) / 2;
      const double sg = q > 0 ? 1.0 : -1.0;
      z_next = z - h * k2 * sg;
      v = -k1 * r * sg + z_next;
    }
  };
  int dead_zone_cases = 0;
  for (double s : {-2.0, -0.3, -1e-3, -1e-4, 0.0, 2e-4, 5e-3, 0.7, 3.0}) {
    for (double z : {-1.0, -0.05, 0.0, 0.01, 0.4}) {
      SuperTwisting<double> c = make_stw(k1, k2, Discretisation::implicit);
      REQUIRE(c.set_z(z).ok());
      double v_ref = 0;
      double z_ref = 0;
      reference(s, z, v_ref, z_ref);
      if (std::abs(s + h * z) <= h * h * k2) ++dead_zone_cases;
      const double v = c.update(s, h);
      CHECK(v == Approx(v_ref).margin(1e-12));
      CHECK(c.z() == Approx(z_ref).margin(1e-12));
      // and the defining implicit relations hold at the predicted s+ = s + h v:
      const double s_next = s + h * v;
      CHECK(v == Approx(-k1 * aug::control::signed_sqrt(s_next) + c.z()).margin(1e-9));
    }
  }
  CHECK(dead_zone_cases >= 3);  // both branches exercised
}

TEST_CASE("STW, implicit form does not chatter when the gains are raised 100-fold",
          "[control][stw][implicit]") {
  const double h = 0.01;
  const double explicit_1 = sampled_band(1.5, 1.1, h, Discretisation::explicit_euler);
  const double explicit_100 = sampled_band(150.0, 110.0, h, Discretisation::explicit_euler);
  const double implicit_1 = sampled_band(1.5, 1.1, h, Discretisation::implicit);
  const double implicit_100 = sampled_band(150.0, 110.0, h, Discretisation::implicit);
  WARN("steady band, h = 0.01: explicit x1 " << explicit_1 << ", explicit x100 " << explicit_100
                                             << ", implicit x1 " << implicit_1 << ", implicit x100 "
                                             << implicit_100);
  CHECK(explicit_100 > 100 * explicit_1);  // explicit Euler chatters with the gains
  // The implicit band does not grow with the gains: it is the O(h |d|) floor of the scheme
  // (h A = 0.005 here), so it is larger than explicit Euler's O(h^2) band at the nominal gains.
  CHECK(implicit_100 < 1.2 * implicit_1);
  CHECK(implicit_100 < 1.2 * h * Sine<double>{}.A);
  CHECK(implicit_100 < 0.02 * explicit_100);
  // ... and it is first order in h.
  const double implicit_100_h4 = sampled_band(150.0, 110.0, h / 4, Discretisation::implicit);
  WARN("implicit x100 band, h/4: " << implicit_100_h4 << ", ratio "
                                   << implicit_100 / implicit_100_h4);
  CHECK(implicit_100 / implicit_100_h4 == Approx(4.0).epsilon(0.2));
}

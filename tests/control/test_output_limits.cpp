// SPDX-License-Identifier: MIT
// Output limits and anti-windup: conditional integration and the bound on |z|.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>

#include "aug/control/generalized_super_twisting.hpp"
#include "aug/control/output_limits.hpp"
#include "aug/control/super_twisting.hpp"
#include "aug/control/variable_gain_super_twisting.hpp"

using aug::control::Discretisation;
using aug::control::OutputLimits;
using aug::control::Saturation;
using aug::control::SuperTwisting;
using aug::control::SuperTwistingParams;

namespace {

template <class Scalar>
SuperTwisting<Scalar> make_limited(Scalar v_min, Scalar v_max, Discretisation disc,
                                   Scalar z_max = std::numeric_limits<Scalar>::infinity()) {
  SuperTwistingParams<Scalar> p;
  p.k1 = Scalar(1.5);
  p.k2 = Scalar(1.1);
  p.limits.v_min = v_min;
  p.limits.v_max = v_max;
  p.limits.z_max = z_max;
  p.discretisation = disc;
  const auto r = SuperTwisting<Scalar>::create(p);
  REQUIRE(r.ok());
  return r.value();
}

}  // namespace

TEMPLATE_TEST_CASE("Output limits are validated and name the field", "[control][limits]", float,
                   double) {
  OutputLimits<TestType> l;
  CHECK(l.validate().ok());  // unlimited by default
  l.v_min = TestType(1);
  l.v_max = TestType(-1);
  CHECK(std::strcmp(l.validate().error().field, "v_max") == 0);
  CHECK(l.validate().error().has_limit);
  l.v_max = TestType(2);
  l.z_max = TestType(0);
  CHECK(std::strcmp(l.validate().error().field, "z_max") == 0);
  l.z_max = std::numeric_limits<TestType>::quiet_NaN();
  CHECK(std::strcmp(l.validate().error().field, "z_max") == 0);
  l.z_max = TestType(1);
  l.v_min = std::numeric_limits<TestType>::quiet_NaN();
  CHECK(std::strcmp(l.validate().error().field, "v_min") == 0);

  // refused at construction and at runtime; the old limits are kept
  SuperTwistingParams<TestType> p;
  p.k1 = TestType(1);
  p.k2 = TestType(1);
  p.limits = l;
  CHECK(std::strcmp(SuperTwisting<TestType>::create(p).error().field, "v_min") == 0);
  auto c = make_limited(TestType(-1), TestType(1), Discretisation::explicit_euler);
  CHECK_FALSE(c.set_output_limits(l).ok());
  CHECK(c.limits().v_min == TestType(-1));
  l.v_min = TestType(-3);
  l.z_max = TestType(0.25);
  REQUIRE(c.set_z(TestType(2)).ok());
  CHECK(c.set_output_limits(l).ok());
  CHECK(c.limits().v_min == TestType(-3));
  CHECK(c.z() == TestType(0.25));  // z clamped to the new bound
}

TEMPLATE_TEST_CASE("The output is clamped and the saturation reported", "[control][limits]", float,
                   double) {
  auto c = make_limited(TestType(-0.5), TestType(0.2), Discretisation::explicit_euler);
  CHECK(c.update(TestType(4), TestType(0.01)) == TestType(-0.5));  // -1.5 * 2 -> -0.5
  CHECK(c.saturation() == Saturation::lower);
  CHECK(c.update(TestType(-4), TestType(0.01)) == TestType(0.2));
  CHECK(c.saturation() == Saturation::upper);
  CHECK(c.update(TestType(0.0001), TestType(0.01)) == Approx(-0.015).margin(1e-6));
  CHECK(c.saturation() == Saturation::none);
}

TEMPLATE_TEST_CASE("Conditional integration: z moves only out of the saturating direction",
                   "[control][limits]", float, double) {
  const TestType h = TestType(0.01);
  {
    // Explicit Euler, saturated high (z = 5 dominates v). s > 0 drives z down: integrate.
    auto c = make_limited(TestType(-1), TestType(1), Discretisation::explicit_euler);
    REQUIRE(c.set_z(TestType(5)).ok());
    CHECK(c.update(TestType(0.01), h) == TestType(1));
    CHECK(c.z() == Approx(5 - 0.011));
    // s < 0 drives z up, further into the limit: hold.
    REQUIRE(c.set_z(TestType(5)).ok());
    CHECK(c.update(TestType(-0.01), h) == TestType(1));
    CHECK(c.z() == TestType(5));
    // mirror image at the lower limit
    REQUIRE(c.set_z(TestType(-5)).ok());
    CHECK(c.update(TestType(0.01), h) == TestType(-1));
    CHECK(c.z() == TestType(-5));
    REQUIRE(c.set_z(TestType(-5)).ok());
    c.update(TestType(-0.01), h);
    CHECK(c.z() == Approx(-5 + 0.011));
  }
  // Both schemes (the implicit one moves z by the sign of the predicted s_{k+1}, not of s_k):
  // saturated high, z never grows; saturated low, z never falls; both directions are exercised.
  for (const auto disc : {Discretisation::explicit_euler, Discretisation::implicit}) {
    int moved = 0;
    int held = 0;
    for (const TestType z0 : {TestType(5), TestType(-5)}) {
      for (const TestType s : {TestType(-1), TestType(-0.01), TestType(0.01), TestType(1)}) {
        auto c = make_limited(TestType(-1), TestType(1), disc);
        REQUIRE(c.set_z(z0).ok());
        c.update(s, h);
        REQUIRE(c.saturation() == (z0 > 0 ? Saturation::upper : Saturation::lower));
        if (z0 > 0) CHECK(c.z() <= z0);
        if (z0 < 0) CHECK(c.z() >= z0);
        (c.z() == z0 ? held : moved) += 1;
      }
    }
    CHECK(moved >= 2);
    CHECK(held >= 2);
  }
  // the continuous form applies the same rule to dz/dt
  const auto c = make_limited(TestType(-1), TestType(1), Discretisation::explicit_euler);
  CHECK(c.continuous(TestType(-0.01), TestType(5)).z_dot == TestType(0));
  CHECK(c.continuous(TestType(0.01), TestType(5)).z_dot == Approx(-1.1));
  CHECK(c.continuous(TestType(-0.01), TestType(5)).v == TestType(1));
  CHECK(c.continuous(TestType(-0.01), TestType(5)).saturation == Saturation::upper);
}

TEMPLATE_TEST_CASE("Anti-windup: |z| stays bounded while the output is saturated",
                   "[control][limits]", float, double) {
  // s_dot = v + 2 with |v| <= 1: the loop cannot hold s, s grows for 10 s. Without conditional
  // integration z would wind up to -k2 t = -11; with it z stops as soon as v saturates.
  for (const auto disc : {Discretisation::explicit_euler, Discretisation::implicit}) {
    auto c = make_limited(TestType(-1), TestType(1), disc);
    const TestType h = TestType(0.01);
    TestType s = TestType(0);
    TestType max_abs_z = TestType(0);
    for (int k = 0; k < 1000; ++k) {
      s += h * (c.update(s, h) + TestType(2));
      max_abs_z = std::max(max_abs_z, std::abs(c.z()));
    }
    CHECK(s > TestType(8));  // really saturated
    CHECK(c.saturation() == Saturation::lower);
    CHECK(max_abs_z < TestType(1));
    // When the perturbation vanishes, s comes back at the full rate |v| = 1 and does not
    // overshoot (a wound-up z = -11 would drive s far below zero).
    int k_back = -1;
    TestType s_min = s;
    for (int k = 0; k < 3000; ++k) {
      s += h * c.update(s, h);
      s_min = std::min(s_min, s);
      if (k_back < 0 && std::abs(s) < TestType(1e-2)) k_back = k;
    }
    INFO("recovery after " << k_back * 0.01 << " s, undershoot " << s_min);
    CHECK(k_back > 0);
    CHECK(k_back * h < TestType(13));
    CHECK(s_min > TestType(-0.2));
    CHECK(std::abs(s) < TestType(1e-3));
  }
}

TEMPLATE_TEST_CASE("Anti-windup: |z| <= z_max in every form", "[control][limits]", float, double) {
  // d = 0.5 needs z = -0.5; with z_max = 0.2 the bound wins (and s cannot converge).
  for (const auto disc : {Discretisation::explicit_euler, Discretisation::implicit}) {
    auto c = make_limited(TestType(-10), TestType(10), disc, TestType(0.2));
    const TestType h = TestType(0.01);
    TestType s = TestType(1);
    TestType max_abs_z = TestType(0);
    for (int k = 0; k < 2000; ++k) {
      s += h * (c.update(s, h) + TestType(0.5));
      max_abs_z = std::max(max_abs_z, std::abs(c.z()));
    }
    CHECK(max_abs_z == TestType(0.2));
    CHECK(s > TestType(0.01));
  }
  const auto c =
      make_limited(TestType(-10), TestType(10), Discretisation::explicit_euler, TestType(0.2));
  CHECK(c.continuous(TestType(1), TestType(-0.2)).z_dot == TestType(0));  // outward: stopped
  CHECK(c.continuous(TestType(-1), TestType(-0.2)).z_dot > TestType(0));  // inward: allowed
}

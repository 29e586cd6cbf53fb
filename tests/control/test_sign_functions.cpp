// SPDX-License-Identifier: MIT
// sign with sign(0) = 0, and phi1, phi2 of the generalised super-twisting (Eqs. 47-48).

#include <catch2/catch.hpp>
#include <cmath>

#include "aug/control/sign_functions.hpp"

using aug::control::phi1;
using aug::control::phi2;
using aug::control::sign;
using aug::control::signed_sqrt;

TEMPLATE_TEST_CASE("sign(0) = 0 and signed square root", "[control][sign]", float, double) {
  CHECK(sign(TestType(0)) == TestType(0));
  CHECK(sign(TestType(-0.0)) == TestType(0));
  CHECK(sign(TestType(3)) == TestType(1));
  CHECK(sign(TestType(-1e-30)) == TestType(-1));
  CHECK(signed_sqrt(TestType(-4)) == Approx(-2.0));
  CHECK(signed_sqrt(TestType(0.25)) == Approx(0.5));
  CHECK(signed_sqrt(TestType(0)) == TestType(0));
}

TEMPLATE_TEST_CASE("phi1 and phi2 as printed, and k3 = 0 gives the classic terms",
                   "[control][sign]", float, double) {
  const TestType k3 = TestType(0.7);
  const TestType s = TestType(-0.09);
  CHECK(phi1(s, k3) == Approx(-0.3 + 0.7 * -0.09));
  CHECK(phi2(s, k3) == Approx(-0.5 - 1.5 * 0.7 * 0.3 + 0.49 * -0.09));
  CHECK(phi1(s) == Approx(-0.3));
  CHECK(phi2(s) == Approx(-0.5));
  CHECK(phi1(TestType(0), k3) == TestType(0));
  CHECK(phi2(TestType(0), k3) == TestType(0));
}

TEST_CASE("phi2 = phi1' phi1 (the identity the Lyapunov design relies on)", "[control][sign]") {
  for (double k3 : {0.0, 0.3, 2.0}) {
    for (double s : {-5.0, -0.4, -1e-3, 2e-4, 0.01, 0.8, 7.0}) {
      const double h = 1e-7 * std::abs(s);
      const double dphi1 = (phi1(s + h, k3) - phi1(s - h, k3)) / (2 * h);
      CHECK(phi2(s, k3) == Approx(dphi1 * phi1(s, k3)).epsilon(1e-6));
    }
  }
}

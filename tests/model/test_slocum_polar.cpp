// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>

#include "aug/model/slocum_polar.hpp"

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

TEST_CASE("the Slocum polar's parameterisations give the literature's values",
          "[model][slocum_polar]") {
  // Merckelbach et al. (2019): AR = 7, sweep 43 deg, e = 0.8, hull C_d1 = 9.7 -> a_w 3.73,
  // C_d1 10.5.
  const double a_w = aug::SlocumPolar<double>::wing_lift_slope(7.0, 43 * kDeg);
  CHECK(a_w == Approx(3.73427).margin(1e-5));
  CHECK(aug::SlocumPolar<double>::induced_drag(a_w, 7.0, 0.8, 9.7) == Approx(10.4925).margin(5e-4));
  CHECK(aug::SlocumPolar<double>{}.a_w == Approx(a_w).margin(1e-5));
}

TEST_CASE("the polar converts to Graver's K coefficients and back", "[model][slocum_polar]") {
  aug::SlocumPolar<double> p;
  p.C_d0 = 0.155;
  const double rho = 1005;
  aug::Hydrodynamics<double> base;
  base.K_M = -42;
  const auto h = p.to_hydrodynamics(rho, base);
  CHECK(h.K_D0 == Approx(0.5 * rho * 0.1 * 0.155).epsilon(1e-14));
  CHECK(h.K_D == Approx(0.5 * rho * 0.1 * 10.5).epsilon(1e-14));
  CHECK(h.K_L == Approx(0.5 * rho * 0.1 * (p.a_w + 3.8)).epsilon(1e-14));
  CHECK(h.K_L0 == 0);
  CHECK(h.K_M == -42);  // the pitch moment terms come from base
  const auto back = aug::SlocumPolar<double>::from_hydrodynamics(h, rho, 0.1);
  CHECK(back.C_d0 == Approx(0.155).epsilon(1e-14));
  CHECK(back.C_d1 == Approx(10.5).epsilon(1e-14));
  CHECK(back.a_w + back.a_h == Approx(p.a_w + p.a_h).epsilon(1e-14));
  // Graver's sample glider in this form (rho 1025, S 0.1): C_d0 = 2.15 / 51.25 = 0.04195.
  const auto graver = aug::SlocumPolar<double>::from_hydrodynamics({}, 1025.0, 0.1);
  CHECK(graver.C_d0 == Approx(0.0419512).epsilon(1e-5));
}

// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>

#include "aug/model/slocum_polar.hpp"
#include "aug/model/steady_glide.hpp"
#include "aug/model/trim.hpp"

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

TEST_CASE("the steady glide at the trim's pitch is the trim", "[model][steady_glide]") {
  const aug::GliderParameters<double> p;
  for (double xi : {-60.0, -40.0, -25.0, -12.0, 12.0, 25.0, 45.0}) {
    for (double V : {0.1, 0.3, 0.55}) {
      const auto t = aug::compute_trim(p, xi * kDeg, V).value();
      const auto s = aug::steady_glide(p.hydro, t.m_em, p.g, t.theta);
      INFO("xi = " << xi << " deg, V = " << V);
      REQUIRE(s.flying);
      CHECK(s.xi == Approx(t.xi).margin(1e-12));
      CHECK(s.alpha == Approx(t.alpha).margin(1e-12));
      CHECK(s.V == Approx(V).epsilon(1e-10));
      CHECK(s.z_dot() == Approx(-V * std::sin(t.xi)).epsilon(1e-10));
    }
  }
}

TEST_CASE("no steady glide: wrong buoyancy or a pitch shallower than the polar allows",
          "[model][steady_glide]") {
  const aug::GliderParameters<double> p;
  CHECK_FALSE(aug::steady_glide(p.hydro, -0.05, p.g, -25 * kDeg).flying);  // light, nose down
  CHECK_FALSE(aug::steady_glide(p.hydro, 0.05, p.g, 25 * kDeg).flying);    // heavy, nose up
  CHECK_FALSE(aug::steady_glide(p.hydro, 0.05, p.g, 0.0).flying);
  // The Slocum polar's shallowest glide is 19.0 deg at alpha 7.0 deg: no steady glide with a
  // pitch shallower than -11.91 deg (Graver's polar glides at any nose-down pitch).
  const auto h = aug::SlocumPolar<double>{}.to_hydrodynamics(1005.0);
  const double xi_min = -aug::shallowest_glide_angle(h, -1.0);
  const double theta_min = -xi_min + aug::trim_angle_of_attack(h, -xi_min);
  CHECK(xi_min / kDeg == Approx(18.98).margin(0.01));
  CHECK(theta_min / kDeg == Approx(-11.914).margin(0.001));
  const auto s = aug::steady_glide(h, 0.3, p.g, theta_min + 0.01 * kDeg);
  CHECK_FALSE(s.flying);
  CHECK(s.V == 0);
  CHECK(aug::steady_glide(h, 0.3, p.g, theta_min - 0.01 * kDeg).flying);
  CHECK(aug::steady_glide(p.hydro, 0.05, p.g, -2 * kDeg).flying);
}

TEST_CASE("the steady glide and the Slocum polar in float", "[model][steady_glide][float]") {
  const aug::GliderParameters<float> p;
  const auto t = aug::compute_trim(p, -25 * float(kDeg), 0.3f).value();
  const auto s = aug::steady_glide(p.hydro, t.m_em, p.g, t.theta);
  REQUIRE(s.flying);
  CHECK(s.V == Approx(0.3).epsilon(1e-4));
  const auto h = aug::SlocumPolar<float>{}.to_hydrodynamics(1005.0f);
  CHECK(h.K_L == Approx(378.597).epsilon(1e-5));
}

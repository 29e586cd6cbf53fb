// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "aug/model/glider.hpp"
#include "aug/model/trim.hpp"

namespace st = aug::state;
namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

TEST_CASE("trim matches the reference values of docs/model.md", "[model][trim]") {
  const aug::GliderParameters<double> p;
  const auto dive = aug::compute_trim(p, -25 * kDeg, 0.3);
  REQUIRE(dive.ok());
  const auto& d = dive.value();
  CHECK(d.alpha == Approx(0.035302).margin(1e-6));
  CHECK(d.theta == Approx(-0.401030).margin(1e-6));
  CHECK(d.m_em == Approx(0.047349).margin(1e-6));
  CHECK(d.m_b == Approx(1.047349).margin(1e-6));
  CHECK(d.r_p1 == Approx(0.019830).margin(1e-6));
  CHECK(d.xi == Approx(-25 * kDeg).margin(1e-15));
  CHECK(std::hypot(d.v1, d.v3) == Approx(0.3).margin(1e-15));

  const auto climb = aug::compute_trim(p, 25 * kDeg, 0.3);
  REQUIRE(climb.ok());
  CHECK(climb.value().m_b == Approx(0.952651).margin(1e-6));
}

TEST_CASE("every derivative is zero at the +-25 deg trims", "[model][trim]") {
  const aug::GliderModel<double> m;
  for (double xi : {-25.0, 25.0, -45.0, 10.0, 60.0}) {
    const auto t = aug::compute_trim(m.parameters(), xi * kDeg, 0.3);
    REQUIRE(t.ok());
    const auto dx = m.derivative(0.0, t.value().state(), aug::GliderInput<double>::Zero());
    INFO("xi = " << xi << " deg");
    CHECK(dx.head<st::dynamic_size>().cwiseAbs().maxCoeff() < 1e-12);
    CHECK(aug::GliderModel<double>::xi(t.value().state()) == Approx(xi * kDeg).margin(1e-12));
  }
}

TEST_CASE("the +xi and -xi trims mirror each other", "[model][trim]") {
  const aug::GliderParameters<double> p;  // K_L0 = K_M0 = 0: the polar is symmetric
  for (double xi : {8.0, 25.0, 40.0, 75.0}) {
    const auto a = aug::compute_trim(p, xi * kDeg, 0.3).value();
    const auto b = aug::compute_trim(p, -xi * kDeg, 0.3).value();
    INFO("xi = " << xi);
    CHECK(a.theta == Approx(-b.theta).margin(1e-14));
    CHECK(a.alpha == Approx(-b.alpha).margin(1e-14));
    CHECK(a.m_em == Approx(-b.m_em).margin(1e-14));
    CHECK(a.r_p1 == Approx(-b.r_p1).margin(1e-14));
    CHECK(a.v1 == Approx(b.v1).margin(1e-14));
    CHECK(a.v3 == Approx(-b.v3).margin(1e-14));
    CHECK(a.m_b + b.m_b == Approx(2 * (p.m_df - p.m_h - p.m_p)).margin(1e-14));
  }
}

TEST_CASE("infeasible trims are refused with the reason", "[model][trim]") {
  const aug::GliderParameters<double> p;
  const double xi_min = aug::shallowest_glide_angle(p.hydro, -1.0);
  CHECK(xi_min / kDeg == Approx(-6.3148).margin(1e-3));
  CHECK(aug::shallowest_glide_angle(p.hydro, 1.0) == Approx(-xi_min));
  // Just beyond and just inside the limit.
  CHECK(aug::compute_trim(p, xi_min * 1.0001, 0.3).ok());
  const auto shallow = aug::compute_trim(p, xi_min * 0.9999, 0.3);
  REQUIRE_FALSE(shallow.ok());
  CHECK(std::string(shallow.error().field) == "xi_d");
  CHECK(shallow.error().has_limit);
  CHECK(shallow.error().limit == Approx(xi_min));

  const auto level = aug::compute_trim(p, 0.0, 0.3);
  REQUIRE_FALSE(level.ok());
  CHECK(level.error().has_limit);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const struct {
    double xi, V;
    const char* field;
  } bad[] = {{nan, 0.3, "xi_d"}, {-0.4, nan, "V_d"},       {-0.4, 0.0, "V_d"},
             {-0.4, -1, "V_d"},  {90 * kDeg, 0.3, "xi_d"}, {-2.0, 0.3, "xi_d"}};
  for (const auto& b : bad) {
    const auto r = aug::compute_trim(p, b.xi, b.V);
    INFO("xi = " << b.xi << ", V = " << b.V);
    REQUIRE_FALSE(r.ok());
    CHECK(std::string(r.error().field) == b.field);
  }
  // A climb so fast that it would need negative ballast.
  const auto fast = aug::compute_trim(p, 25 * kDeg, 5.0);
  REQUIRE_FALSE(fast.ok());
  CHECK(std::string(fast.error().field) == "V_d");
  // Bad parameters are refused too.
  aug::GliderParameters<double> q;
  q.m_p = -9;
  REQUIRE_FALSE(aug::compute_trim(q, -0.4, 0.3).ok());
}

TEST_CASE("steep glides stay accurate (no cancellation near 90 deg)", "[model][trim]") {
  const aug::GliderModel<double> m;
  const auto t = aug::compute_trim(m.parameters(), -89.9 * kDeg, 0.3);
  REQUIRE(t.ok());
  const auto dx = m.derivative(0.0, t.value().state(), aug::GliderInput<double>::Zero());
  CHECK(dx.head<st::dynamic_size>().cwiseAbs().maxCoeff() < 1e-10);
}

TEST_CASE("float trim agrees with double", "[model][trim][float]") {
  const auto d = aug::compute_trim(aug::GliderParameters<double>{}, -25 * kDeg, 0.3).value();
  const auto f = aug::compute_trim(aug::GliderParameters<float>{}, float(-25 * kDeg), 0.3f).value();
  CHECK(f.theta == Approx(d.theta).margin(1e-5));
  CHECK(f.alpha == Approx(d.alpha).margin(1e-5));
  CHECK(f.m_em == Approx(d.m_em).margin(1e-5));
  CHECK(f.m_b == Approx(d.m_b).margin(1e-5));
  CHECK(f.r_p1 == Approx(d.r_p1).margin(1e-5));
}

TEST_CASE("a trim is finite or refused at any speed and glide angle", "[model][trim]") {
  const aug::GliderParameters<double> p;
  const double inf = std::numeric_limits<double>::infinity();
  const double big = std::numeric_limits<double>::max();
  for (double V : {1e-300, 1e-6, 0.01, 0.3, 1.0, 4.999, 5.0, 5.0000001, 6.0, 1e3, 1e10, 1e154,
                   1e200, 1e308, big, inf}) {
    for (double xi = -89.5; xi <= 89.5; xi += 0.5) {
      const auto t = aug::compute_trim(p, xi * kDeg, V);
      INFO("V = " << V << ", xi = " << xi << " deg");
      if (V > aug::kTrimSpeedMax) {
        REQUIRE_FALSE(t.ok());
        CHECK(std::string(t.error().field) == "V_d");
        if (std::isfinite(V)) {  // inf: "must be finite"
          CHECK(t.error().has_limit);
          CHECK(t.error().limit == aug::kTrimSpeedMax);
        }
        continue;
      }
      if (!t.ok()) continue;
      const auto& v = t.value();
      for (double x : {v.theta, v.alpha, v.xi, v.m_em, v.m_b, v.r_p1, v.v1, v.v3, v.V})
        CHECK(std::isfinite(x));
    }
  }
  // The float instantiation refuses the same speeds (V^2 overflows float near 1.8e19).
  CHECK_FALSE(aug::compute_trim(aug::GliderParameters<float>{}, -0.4f, 1e20f).ok());
}

TEST_CASE("ballast forward of the centre of buoyancy: the trim balances its moment",
          "[model][trim][ballast]") {
  aug::GliderParameters<double> p;
  const auto at_cb = aug::compute_trim(p, -25 * kDeg, 0.3).value();
  p.r_b = 0.1;
  const auto fwd = aug::compute_trim(p, -25 * kDeg, 0.3).value();
  // Same flight, the mass moved aft by m_b r_b / m_p; a steady glide still.
  CHECK(fwd.theta == at_cb.theta);
  CHECK(fwd.m_b == at_cb.m_b);
  CHECK(fwd.r_p1 == Approx(at_cb.r_p1 - at_cb.m_b * 0.1 / 9).margin(1e-12));
  const auto dx =
      aug::GliderModel<double>(p).derivative(0, fwd.state(), aug::GliderInput<double>::Zero());
  for (int i = 0; i < st::dynamic_size; ++i)
    CHECK(std::abs(dx[i]) < 1e-12);
}

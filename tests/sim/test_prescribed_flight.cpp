// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "aug/world/prescribed_flight.hpp"

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// A constant-pitch dive at depth: p from z, constant buoyancy drive and density.
std::vector<aug::sim::FlightInput> constant_dive(double theta, double V_bp, double seconds) {
  std::vector<aug::sim::FlightInput> in;
  for (double t = 0; t <= seconds; t += 1.0) {
    aug::sim::FlightInput s;
    s.t = t;
    s.p = 1005 * 9.81 * (1 + 0.1 * t);  // 1 m at t = 0, sinking 0.1 m/s (surface logic off)
    s.theta = theta;
    s.V_bp = V_bp;
    s.rho = 1005;
    in.push_back(s);
  }
  return in;
}
}  // namespace

TEST_CASE("with constant inputs the dynamic flight settles on the steady glide",
          "[sim][prescribed_flight]") {
  aug::sim::FlightVehicle v;
  v.glider.m_h = 60.1;
  v.m_b = 1;
  v.kappa = 0;
  v.V_g = 70.1 / 1005;
  v.glider.m_f1 = 14;
  v.glider.m_f3 = 64.5;
  const auto in = constant_dive(-22 * kDeg, -150e-6, 400);
  const auto steady = aug::sim::steady_flight(in, v);
  const auto dyn = aug::sim::dynamic_flight(in, v, {0.5, 0.0});
  const std::size_t last = in.size() - 1;
  REQUIRE(steady.V[last] > 0.2);
  CHECK(dyn.V[last] == Approx(steady.V[last]).epsilon(1e-6));
  CHECK(dyn.alpha[last] == Approx(steady.alpha[last]).margin(1e-7));
  CHECK(dyn.z_dot[last] == Approx(steady.z_dot[last]).epsilon(1e-6));
  // ...and it starts from rest: the first seconds lag the steady speed.
  CHECK(dyn.V[5] < 0.9 * steady.V[5]);
}

TEST_CASE("the hull's compressibility and the buoyancy drive change the steady speed",
          "[sim][prescribed_flight]") {
  aug::sim::FlightVehicle v;
  v.glider.m_h = 60.1;
  v.V_g = 70.1 / 1005;
  const auto in = constant_dive(-22 * kDeg, -150e-6, 10);
  v.kappa = 0;
  const double V0 = aug::sim::steady_flight(in, v).V[5];
  v.kappa = 5e-10;  // a smaller hull at depth: heavier, faster dive
  CHECK(aug::sim::steady_flight(in, v).V[5] > V0);
  CHECK(v.m_em(in[5]) == Approx(70.1 - 1005 * (70.1 / 1005 * (1 - 5e-10 * in[5].p) - 150e-6)));
}

TEST_CASE("at the surface the dynamic flight rests", "[sim][prescribed_flight]") {
  aug::sim::FlightVehicle v;
  v.glider.m_h = 60.1;
  v.V_g = 70.1 / 1005;
  auto in = constant_dive(-22 * kDeg, -150e-6, 60);
  for (auto& s : in)
    s.p = 0.2e4;  // 0.2 m: above the 0.5 m surface threshold
  const auto dyn = aug::sim::dynamic_flight(in, v);
  for (double V : dyn.V)
    CHECK(V == 0);
}

// SPDX-License-Identifier: MIT
#include "aug/world/sensors.hpp"

#include <catch2/catch.hpp>

#include <cmath>

namespace {
using aug::GliderState;
using aug::sim::Sensors;
using aug::sim::SensorSet;
namespace state = aug::state;

GliderState<double> ramp(int k) {
  GliderState<double> x = GliderState<double>::Zero();
  x[state::theta] = 0.01 * k;
  x[state::z] = 0.5 * k;
  x[state::v1] = 0.3;
  return x;
}
}  // namespace

TEST_CASE("sensors: exact by default", "[sim][sensors]") {
  Sensors s(SensorSet{});
  for (int k = 0; k < 5; ++k)
    CHECK(s.measure(ramp(k)) == ramp(k));
}

TEST_CASE("sensors: bias, quantum and delay as written, the rest exact", "[sim][sensors]") {
  SensorSet set;
  auto& th = set.by_state[state::theta];
  th.present = true;
  th.bias = 0.002;
  th.delay = 3;
  auto& z = set.by_state[state::z];
  z.present = true;
  z.quantum = 0.2;
  Sensors s(set);
  for (int k = 0; k < 10; ++k) {
    const auto y = s.measure(ramp(k));
    const int lag = k < 3 ? k : 3;  // the oldest sample until three are stored
    CHECK(y[state::theta] == Approx(0.01 * (k - lag) + 0.002).margin(1e-15));
    CHECK(y[state::z] == Approx(0.2 * std::round(0.5 * k / 0.2)).margin(1e-12));
    CHECK(y[state::v1] == 0.3);  // no model: exact
  }
}

TEST_CASE("sensors: seeded noise has the stated sigma and repeats with the seed",
          "[sim][sensors]") {
  SensorSet set;
  set.seed = 42;
  auto& q = set.by_state[state::omega2];
  q.present = true;
  q.sigma = 0.5;
  Sensors a(set), b(set);
  set.seed = 43;
  Sensors c(set);
  double sum = 0, sum2 = 0;
  bool differs = false;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double ya = a.measure(ramp(0))[state::omega2];
    CHECK(ya == b.measure(ramp(0))[state::omega2]);
    differs = differs || ya != c.measure(ramp(0))[state::omega2];
    sum += ya;
    sum2 += ya * ya;
  }
  CHECK(differs);
  CHECK(sum / n == Approx(0).margin(0.02));
  CHECK(std::sqrt(sum2 / n) == Approx(0.5).epsilon(0.03));
}

TEST_CASE("sensors: bad models are refused with the field named", "[sim][sensors]") {
  aug::sim::SensorModel m;
  m.sigma = -1;
  CHECK(std::string(m.validate().error().field) == "sigma");
  m = {};
  m.delay = 65;
  CHECK(std::string(m.validate().error().field) == "delay");
  m = {};
  m.quantum = std::nan("");
  CHECK(std::string(m.validate().error().field) == "quantum");
}

// SPDX-License-Identifier: MIT
// The servo actuators of the plant (aug/world/actuators.hpp): drive speed, deadband, backlash,
// pump on/off, rate vs depth, tank range.
#include "aug/world/actuators.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "aug/model/trim.hpp"
#include "aug/world/glider_plant.hpp"

namespace {
using aug::sim::ActuatorModel;
using aug::sim::ActuatorSpec;
using aug::sim::ServoActuators;
using State = aug::GliderState<double>;
namespace state = aug::state;
namespace input = aug::input;
constexpr double kDt = 1e-3, kKgPerCm3 = 1025e-6;

ActuatorSpec slocum() {
  ActuatorSpec a;
  a.model = ActuatorModel::servo;
  a.mass_speed = 2.54e-3;
  a.mass_deadband = 1e-3;
  a.r_p1_max = 0.025;
  a.pump_rates = {{0.0, 32.0}, {100.0, 4.0}};
  a.pump_deadband = 10;
  a.m_b_min = 0.75;
  a.m_b_max = 1.25;
  return a;
}

/// The actuator states under the applied input, integrated exactly over each sample (w1 and u_b
/// are held: what RK4 does for these linear states).
struct Drives {
  State x = State::Zero();
  ServoActuators servo;
  double max_speed = 0;
  Drives() { x[state::m_b] = 1.0; }
  void run(const ActuatorSpec& a, double r_set, double m_b_set, double seconds) {
    for (int k = 0; k < int(std::lround(seconds / kDt)); ++k) {
      const auto u = servo.apply(a, x, r_set, m_b_set, kDt, kKgPerCm3);
      x[state::r_p1] += x[state::r_p1_dot] * kDt + u[input::w1] * kDt * kDt / 2;
      x[state::r_p1_dot] += u[input::w1] * kDt;
      x[state::m_b] += u[input::u_b] * kDt;
      max_speed = std::max(max_speed, std::abs(x[state::r_p1_dot]));
    }
  }
};
}  // namespace

TEST_CASE("servo: the default is ideal and valid; the spec's errors name the key",
          "[sim][actuators]") {
  CHECK_FALSE(ActuatorSpec{}.servo());
  CHECK(slocum().validate().ok());
  ActuatorSpec a = slocum();
  a.mass_speed = 0;
  CHECK(std::string(a.validate().error().field) == "actuators.mass_speed");
  a = slocum();
  a.pump_rates = {{10, 32}, {5, 4}};
  CHECK(std::string(a.validate().error().field) == "actuators.pump_rate.depth");
  a = slocum();
  a.mass_backlash = 0.03;
  CHECK(std::string(a.validate().error().field) == "actuators.mass_backlash");
}

TEST_CASE("servo: the battery moves at the drive speed and stops at its setpoint",
          "[sim][actuators]") {
  const ActuatorSpec a = slocum();
  Drives d;
  d.run(a, 0.010, 1.0, 2.0);
  // 2 s at 2.54 mm/s (one sample to start)
  CHECK(d.x[state::r_p1] == Approx(2 * 2.54e-3).margin(3e-6));
  CHECK(d.max_speed <= 2.54e-3 * (1 + 1e-9));
  d.run(a, 0.010, 1.0, 4.0);  // 3.94 s for 10 mm: arrived
  CHECK(d.x[state::r_p1] == Approx(0.010).margin(3e-6));
  CHECK(d.servo.mass_direction() == 0);
  CHECK(std::abs(d.x[state::r_p1_dot]) < 1e-5);
  CHECK(d.max_speed <= 2.54e-3 * (1 + 1e-9));
}

TEST_CASE("servo: a setpoint within the deadband does not start the drive", "[sim][actuators]") {
  const ActuatorSpec a = slocum();
  Drives d;
  d.run(a, 0.0009, 1.0, 1.0);  // 0.9 mm < 1 mm deadband
  CHECK(d.x[state::r_p1] == 0);
  d.run(a, 0.0015, 1.0, 1.0);  // beyond: runs all the way to the setpoint
  CHECK(d.x[state::r_p1] == Approx(0.0015).margin(3e-6));
  d.run(a, 0.0015 - 0.0008, 1.0, 1.0);  // back by 0.8 mm: stays
  CHECK(d.x[state::r_p1] == Approx(0.0015).margin(3e-6));
}

TEST_CASE("servo: the range limits the drive", "[sim][actuators]") {
  const ActuatorSpec a = slocum();
  Drives d;
  d.run(a, 0.1, 1.0, 15.0);
  CHECK(d.x[state::r_p1] == Approx(0.025).margin(3e-6));
  CHECK(d.x[state::r_p1] <= 0.025 + 1e-12);
}

TEST_CASE("servo: backlash: a reversal first takes up the gap", "[sim][actuators]") {
  ActuatorSpec a = slocum();
  a.mass_backlash = 0.5e-3;
  Drives d;
  d.run(a, 0.005, 1.0, 3.0);  // forward: the mass trails the drive by half the gap
  CHECK(d.servo.drive_position() == Approx(0.005).margin(1e-9));
  CHECK(d.x[state::r_p1] == Approx(0.005 - 0.25e-3).margin(3e-6));
  // Back by 2 mm: the drive moves 2 mm, the mass 2 mm minus the whole gap.
  d.run(a, 0.003, 1.0, 2.0);
  CHECK(d.servo.drive_position() == Approx(0.003).margin(1e-9));
  CHECK(d.x[state::r_p1] == Approx(0.003 + 0.25e-3).margin(3e-6));
}

TEST_CASE("servo: the pump is on at its rate beyond the deadband, then off", "[sim][actuators]") {
  const ActuatorSpec a = slocum();
  Drives d;                               // z = 0: 32 cm^3/s
  d.run(a, 0, 1.0 + 9 * kKgPerCm3, 1.0);  // 9 cm^3 < 10 cm^3: off
  CHECK(d.x[state::m_b] == 1.0);
  const auto u = ServoActuators{}.apply(a, d.x, 0, 1.05, kDt, kKgPerCm3);
  CHECK(u[input::u_b] == Approx(32 * kKgPerCm3));  // on, at the full rate
  d.run(a, 0, 1.05, 3.0);                          // 48.8 cm^3 in 1.5 s, then off
  CHECK(d.x[state::m_b] == Approx(1.05).margin(1e-9));
  CHECK(d.servo.pump_direction() == 0);
}

TEST_CASE("servo: the pump rate follows the depth table", "[sim][actuators]") {
  const ActuatorSpec a = slocum();
  CHECK(a.pump_rate(0) == 32);
  CHECK(a.pump_rate(50) == Approx(18));
  CHECK(a.pump_rate(100) == 4);
  CHECK(a.pump_rate(500) == 4);  // constant beyond the table
  Drives d;
  d.x[state::z] = 100;  // deep: 4 cm^3/s
  d.run(a, 0, 0.9, 1.0);
  CHECK(d.x[state::m_b] == Approx(1.0 - 4 * kKgPerCm3).margin(1e-9));
}

TEST_CASE("servo: the tank range bounds the pump", "[sim][actuators]") {
  const ActuatorSpec a = slocum();
  Drives d;
  d.run(a, 0, 5.0, 20.0);  // asked beyond the tank: stops at m_b_max
  CHECK(d.x[state::m_b] == Approx(1.25).margin(1e-12));
  d.run(a, 0, -1.0, 30.0);
  CHECK(d.x[state::m_b] == Approx(0.75).margin(1e-12));
}

TEST_CASE("servo in the plant: the ideal default passes the controller's commands through",
          "[sim][actuators]") {
  aug::sim::GliderWorld world;
  const aug::GliderParameters<double> p;
  aug::sim::GliderPlant plant(p, world);
  aug::control::ControlSample<double> cs;
  cs.u << 0.3, -0.002;
  const State x = aug::compute_trim(p, -0.4363, 0.3).value().state();
  CHECK(plant.actuate(0, kDt, x, {}, cs) == cs.u);
  world.actuators = slocum();
  cs.r_p1_ref = x[state::r_p1] - 0.005;  // 5 mm aft: the drive starts aft at its speed
  const auto u = plant.actuate(0, kDt, x, {}, cs);
  CHECK(u[input::w1] == Approx(-2.54e-3 / kDt));
}

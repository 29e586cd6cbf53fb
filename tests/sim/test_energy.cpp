// The energy bookkeeping (aug/sim/energy.hpp) against hand calculations.
#include <catch2/catch.hpp>
#include <cmath>

#include "aug/sim/energy.hpp"

using aug::sim::EnergyAccumulator;
using aug::sim::EnergyModel;
using aug::sim::TraceRow;
namespace state = aug::state;

namespace {
TraceRow row(double t, double z, double m_b, double r_p1 = 0, double theta = 0, double w1 = 0) {
  TraceRow r;
  r.t = t;
  r.x[state::z] = z;
  r.x[state::m_b] = m_b;
  r.x[state::r_p1] = r_p1;
  r.x[state::theta] = theta;
  r.w1 = w1;
  return r;
}
}  // namespace

TEST_CASE("pump energy of a known pumping profile at a known depth, by hand", "[sim][energy]") {
  EnergyModel e;
  e.pump_efficiency = 0.4;
  e.valve_power = 2.0;
  e.hotel_power = 0;
  const double g = 9.81;
  EnergyAccumulator acc(e, 9.0, g);
  // Pump 0.1 kg of sea water out at 200 m over 100 s, rows every 1 s.
  for (int k = 0; k <= 100; ++k)
    acc.add(row(k, 200.0, 1.0 - 0.001 * k));
  // W = p dV / eta = (rho g z) (dm / rho) / eta = g z dm / eta.
  const double by_hand = g * 200.0 * 0.1 / 0.4;  // 490.5 J
  CHECK(acc.use().pump == Approx(by_hand).epsilon(1e-9));
  // Then pump 0.05 kg in over 30 s: the valve's 2 W for 30 s, whatever the depth.
  for (int k = 1; k <= 30; ++k)
    acc.add(row(100 + k, 200.0, 0.9 + 0.05 * k / 30.0));
  CHECK(acc.use().pump == Approx(by_hand + 2.0 * 30).epsilon(1e-9));
  // Holding the ballast costs nothing; at the surface (z = 0) pumping out costs nothing.
  acc.add(row(140, 200.0, 0.95));
  CHECK(acc.use().pump == Approx(by_hand + 60).epsilon(1e-9));
  CHECK(acc.use().drive == 0);
  CHECK(acc.use().hotel == 0);
}

TEST_CASE("pumping out across depths uses the interval's mean depth", "[sim][energy]") {
  EnergyModel e;  // eta 0.5
  EnergyAccumulator acc(e, 9.0, 9.81);
  acc.add(row(0, 100.0, 1.0));
  acc.add(row(10, 110.0, 0.9));  // 0.1 kg out between 100 and 110 m
  CHECK(acc.use().pump == Approx(9.81 * 105.0 * 0.1 / 0.5));
  CHECK(acc.use().hotel == Approx(e.hotel_power * 10));
}

TEST_CASE("moving-mass drive energy by hand: gravity along the rail and inertia", "[sim][energy]") {
  EnergyModel e;
  e.drive_efficiency = 0.25;
  e.hotel_power = 0;
  const double m_p = 9.0, g = 9.81, theta = 0.4;  // nose up: the mass's weight pulls it aft
  EnergyAccumulator acc(e, m_p, g);
  // Forward at 2 mm/s for 10 s at constant pitch (w1 = 0): F = m_p g sin(theta), W = F dr.
  for (int k = 0; k <= 100; ++k)
    acc.add(row(0.1 * k, 50, 1.0, 0.002 * 0.1 * k, theta));
  const double forward = m_p * g * std::sin(theta) * 0.02 / 0.25;
  CHECK(acc.use().drive == Approx(forward).epsilon(1e-9));
  // Back aft: gravity does the work, no regeneration: nothing drawn, nothing returned.
  for (int k = 1; k <= 100; ++k)
    acc.add(row(10 + 0.1 * k, 50, 1.0, 0.02 - 0.002 * 0.1 * k, theta));
  CHECK(acc.use().drive == Approx(forward).epsilon(1e-9));
  // With an acceleration command: F = m_p (w1 + g sin theta) over the interval it was held.
  EnergyAccumulator acc2(e, m_p, g);
  acc2.add(row(0, 50, 1.0, 0.0, 0.0, 0.5));
  acc2.add(row(0.1, 50, 1.0, 0.0025, 0.0, 0.0));
  CHECK(acc2.use().drive == Approx(m_p * 0.5 * 0.0025 / 0.25));
}

TEST_CASE("regeneration returns a share of the work the load does", "[sim][energy]") {
  EnergyModel e;
  e.regeneration = true;
  e.regeneration_efficiency = 0.5;
  e.hotel_power = 0;
  const double m_p = 9.0, g = 9.81, theta = 0.4;
  EnergyAccumulator acc(e, m_p, g);
  acc.add(row(0, 50, 1.0, 0.02, theta));
  acc.add(row(10, 50, 1.0, 0.0, theta));  // 2 cm aft, pulled by gravity
  CHECK(acc.use().drive == Approx(-0.5 * m_p * g * std::sin(theta) * 0.02));
}

TEST_CASE("the hotel load is power times time; bad parameters are named", "[sim][energy]") {
  EnergyModel e;
  e.hotel_power = 0.75;
  EnergyAccumulator acc(e, 9.0, 9.81);
  acc.add(row(0, 10, 1.0));
  acc.add(row(3600, 10, 1.0));
  CHECK(acc.use().hotel == Approx(0.75 * 3600));
  CHECK(acc.use().total() == Approx(0.75 * 3600));
  e.pump_efficiency = 0;
  CHECK(std::string(e.validate().error().field) == "energy.pump_efficiency");
  e.pump_efficiency = 0.5;
  e.hotel_power = -1;
  CHECK(std::string(e.validate().error().field) == "energy.hotel_power");
  // Values that would overflow the bill to inf (issue 16): a denormal efficiency, a huge power.
  e.hotel_power = 0.5;
  for (double eta : {5e-324, 1e-308, 0.0099}) {
    e.pump_efficiency = eta;
    CHECK(std::string(e.validate().error().field) == "energy.pump_efficiency");
    e.pump_efficiency = 0.5;
    e.drive_efficiency = eta;
    CHECK(std::string(e.validate().error().field) == "energy.drive_efficiency");
    e.drive_efficiency = 0.5;
  }
  e.pump_efficiency = 0.01;
  CHECK(e.validate().ok());
  e.pump_efficiency = 0.5;
  e.valve_power = 1e308;
  CHECK(std::string(e.validate().error().field) == "energy.valve_power");
  e.valve_power = 1.0;
  e.hotel_power = 1001;
  CHECK(std::string(e.validate().error().field) == "energy.hotel_power");
}

// SPDX-License-Identifier: MIT
// The energy bookkeeping (aug/mission/energy.hpp) against hand calculations.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>

#include "aug/mission/energy.hpp"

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
  e.deadband = 0;  // the bare meter: every change of m_b is the engine's
  const double g = 9.81;
  EnergyAccumulator acc(e, 9.0, g);
  // Pump 0.1 kg of sea water out at 200 m over 100 s, rows every 1 s.
  for (int k = 0; k <= 100; ++k)
    acc.add(row(k, 200.0, 1.0 - 0.001 * k));
  // W = p dV / eta = (rho g z) (dm / rho) / eta = g z dm / eta.
  const double by_hand = g * 200.0 * 0.1 / 0.4;  // 490.5 J
  CHECK(acc.use().pump == Approx(by_hand).epsilon(1e-9));
  // Then let 0.05 kg in over 30 s: the valve's 2 W for the time 0.05 kg takes at valve_rate
  // (48.78 cm^3 at 24.4 cm^3/s: 2.0 s), whatever the depth and however slowly m_b rises.
  for (int k = 1; k <= 30; ++k)
    acc.add(row(100 + k, 200.0, 0.9 + 0.05 * k / 30.0));
  const double valve = 2.0 * (0.05 / 1.025e-3) / 24.4;  // 4.0 J
  CHECK(acc.use().pump == Approx(by_hand + valve).epsilon(1e-9));
  // Holding the ballast costs nothing; at the surface (z = 0) pumping out costs nothing.
  acc.add(row(140, 200.0, 0.95));
  CHECK(acc.use().pump == Approx(by_hand + valve).epsilon(1e-9));
  CHECK(acc.use().drive == 0);
  CHECK(acc.use().hotel == 0);
}

TEST_CASE("pumping out across depths uses the interval's mean depth", "[sim][energy]") {
  EnergyModel e;  // eta 0.5
  e.deadband = 0;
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
  // Values that would overflow the bill to inf: a denormal efficiency, a huge power.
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

TEST_CASE("the pump's play: chattering costs nothing, a steady pumping what it moves",
          "[sim][energy]") {
  EnergyModel e;
  e.deadband = 2.0;  // [cm^3]
  e.valve_power = 1.0;
  e.hotel_power = 0;
  e.pump_efficiency = 0.5;
  const double g = 9.81, kg_per_cm3 = 1.025e-3, half = 0.5 * 2.0 * kg_per_cm3;
  {
    // A sliding-mode ballast command reversing every sample: m_b alternates by 0.5 cm^3 at 50 m
    // for 100 s (1 ms samples). The bare meter (deadband 0) charges the valve for every step in
    // (50000 x 0.5 cm^3 at 24.4 cm^3/s) and the pumping out of every step; the play: nothing.
    EnergyModel bare = e;
    bare.deadband = 0;
    EnergyAccumulator acc(e, 9.0, g, kg_per_cm3), raw(bare, 9.0, g, kg_per_cm3);
    for (int k = 0; k <= 100000; ++k) {
      const TraceRow r = row(1e-3 * k, 50.0, 1.0 + (k % 2) * 0.5 * kg_per_cm3);
      acc.add(r);
      raw.add(r);
    }
    CHECK(acc.use().pump == 0);
    CHECK(raw.use().pump ==
          Approx(50000 * 0.5 / 24.4 + 50000 * g * 50.0 * 0.5 * kg_per_cm3 / 0.5).epsilon(1e-6));
  }
  {
    // Pumping 0.1 kg out at 200 m over 100 s, then 0.05 kg back in over 50 s: the engine's
    // ballast lags by the half play, so out: g z (0.1 - half) / eta; in: it starts once m_b
    // has risen by the whole play, so the valve lets 0.05 kg - 2 half in.
    EnergyAccumulator acc(e, 9.0, g, kg_per_cm3);
    for (int k = 0; k <= 1000; ++k)
      acc.add(row(0.1 * k, 200.0, 1.0 - 1e-4 * k));
    CHECK(acc.use().pump == Approx(g * 200.0 * (0.1 - half) / 0.5).epsilon(1e-9));
    for (int k = 1; k <= 500; ++k)
      acc.add(row(100 + 0.1 * k, 200.0, 0.9 + 1e-4 * k));
    const double valve = 1.0 * ((0.05 - 2 * half) / kg_per_cm3) / 24.4;
    CHECK(acc.use().pump == Approx(g * 200.0 * (0.1 - half) / 0.5 + valve).epsilon(1e-9));
  }
  {
    // A chatter superposed on a steady intake: only the intake is paid for.
    EnergyAccumulator acc(e, 9.0, g, kg_per_cm3);
    for (int k = 0; k <= 100000; ++k)
      acc.add(row(1e-3 * k, 50.0, 1.0 + 1e-6 * k + (k % 2) * 0.5 * kg_per_cm3));
    // The engine rises once m_b (with its chatter peak) is half the play above the start, then
    // follows the peaks: it lets in the 0.1 kg of the intake plus the chatter's 0.5 cm^3 minus
    // the half play, once; the 50000 reversals cost nothing.
    const double in = 0.1 + 0.5 * kg_per_cm3 - half;
    CHECK(acc.use().pump == Approx(1.0 * (in / kg_per_cm3) / 24.4).epsilon(1e-3));
  }
  EnergyModel bad;
  bad.deadband = -1;
  CHECK(std::string(bad.validate().error().field) == "energy.deadband");
}

TEST_CASE("the drive bill is the formula's to the bit, with or without regeneration",
          "[sim][energy]") {
  // EnergyAccumulator leaves out sin(theta) where F dr <= 0 is certain without it; the bill must
  // be the one of F = m_p (w1 + g sin(theta)) evaluated on every interval.
  std::uint64_t seed = 2024;
  const auto uniform = [&seed](double lo, double hi) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * double(seed >> 11) * 0x1.0p-53;
  };
  for (const bool regeneration : {false, true}) {
    EnergyModel e;
    e.regeneration = regeneration;
    const double m_p = 9.0, g = 9.81;
    EnergyAccumulator acc(e, m_p, g);
    double drive = 0, r_p1 = 0, theta = 0.5, w1 = 0;
    TraceRow prev = row(0, 50, 1.0, r_p1, theta, w1);
    acc.add(prev);
    for (int k = 1; k <= 20000; ++k) {
      // Chattering and steady travel, pitch across 0 and beyond +-pi/2, commands beyond g.
      r_p1 += k % 3 == 0 ? 0.0 : uniform(-1e-4, 1e-4);
      theta = k % 1000 < 500 ? uniform(-2.0, 2.0) : 0.6 + uniform(-1e-3, 1e-3);
      w1 = k % 7 == 0 ? uniform(-30.0, 30.0) : uniform(-0.5, 0.5);
      const TraceRow r = row(1e-3 * k, 50, 1.0, r_p1, theta, w1);
      const double theta_mean = 0.5 * (r.x[state::theta] + prev.x[state::theta]);
      const double work =
          m_p * (prev.w1 + g * std::sin(theta_mean)) * (r.x[state::r_p1] - prev.x[state::r_p1]);
      if (work > 0)
        drive += work / e.drive_efficiency;
      else if (regeneration)
        drive += e.regeneration_efficiency * work;
      acc.add(r);
      prev = r;
    }
    INFO("regeneration " << regeneration);
    CHECK(acc.use().drive == drive);
  }
}

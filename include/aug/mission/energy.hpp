// SPDX-License-Identifier: MIT
#pragma once
// The energy bill of a run (docs/model.md "Energy"): what the buoyancy pump, the moving-mass drive
// and the hotel load draw from the battery, accumulated from consecutive trace rows (sim layer:
// the controller never sees it). Per interval [t_prev, t] of the trace:
//   pump: the ballast the engine moves is m_b seen through a play (backlash) of width
//         `deadband`: a back-and-forth of m_b smaller than it (the sample-to-sample chattering of
//         an ideal actuator driven by a sliding-mode law: ~1e-4 cm^3 a sample) moves nothing, as
//         no real pump or valve runs for it; a steady change passes through, deadband/2 late;
//   pump, pumping out (the engine's ballast falls by dm > 0): the volume dm / rho pushed out
//         against the ambient gauge pressure rho g z: E = g z dm / eta_pump (mean depth, >= 0);
//   pump, pumping in (it rises by dm): the sea pushes the water in through a valve open for
//         dV / valve_rate (dV = dm / kg_per_cm3): E = valve_power dV / valve_rate; priced by the
//         volume, not by the samples in which m_b rises (which a chattering ideal actuator makes
//         half of all samples whatever the volume);
//   drive: the force along the rail F = m_p (r_p1_ddot + g sin(theta)) (inertia and the rail's
//         share of the mass's weight) times the travel dr: E = F dr / eta_drive when F dr > 0,
//         else -eta_regen |F dr| with regeneration, 0 without (a lead screw holds for free);
//   hotel: a constant power (computer, sensors, communication idle).

#include <algorithm>
#include <cmath>

#include "aug/core/result.hpp"
#include "aug/record/trace.hpp"

namespace aug::sim {

/// [energy]: the consumers' parameters (typical values and their sources: docs/scenarios.md).
struct EnergyModel {
  double pump_efficiency = 0.5;   ///< hydraulic work / electrical energy pumping out
  double valve_power = 1.0;       ///< [W] while pumping in (valve open, pump idle)
  double valve_rate = 24.4;       ///< [cm^3/s] the valve's inflow (0.025 kg/s at 1025 kg/m^3)
  double drive_efficiency = 0.5;  ///< mechanical work / electrical energy of the drive
  bool regeneration = false;      ///< the drive returns energy when the load pushes it
  double regeneration_efficiency = 0.5;
  double hotel_power = 0.5;  ///< [W] constant
  double deadband = 1.0;     ///< [cm^3] play of the pump/valve: smaller back-and-forth is free

  [[nodiscard]] Status validate() const noexcept {
    // The bill divides by the pump's and the drive's efficiency: below 1 % (no real pump or drive)
    // a tiny one overflows it to inf; a power beyond 1 kW (a glider's are ~1 W) overflows it over
    // a long mission.
    const auto fraction = [](double v, double lo) { return std::isfinite(v) && v >= lo && v <= 1; };
    if (!fraction(pump_efficiency, 0.01))
      return Error{"energy.pump_efficiency", "must be in [0.01, 1]", pump_efficiency};
    if (!fraction(drive_efficiency, 0.01))
      return Error{"energy.drive_efficiency", "must be in [0.01, 1]", drive_efficiency};
    if (!(std::isfinite(regeneration_efficiency) && regeneration_efficiency > 0 &&
          regeneration_efficiency <= 1))
      return Error{"energy.regeneration_efficiency", "must be in (0, 1]", regeneration_efficiency};
    if (!(valve_power >= 0 && valve_power <= 1000))
      return Error{"energy.valve_power", "must be in 0..1000 W", valve_power};
    if (!(hotel_power >= 0 && hotel_power <= 1000))
      return Error{"energy.hotel_power", "must be in 0..1000 W", hotel_power};
    // valve_rate divides the volume let in: below 0.01 cm^3/s (no real valve) the bill overflows.
    if (!(valve_rate >= 0.01 && valve_rate <= 10000))
      return Error{"energy.valve_rate", "must be in 0.01..10000 cm^3/s", valve_rate};
    if (!std::isfinite(deadband) || deadband < 0 || deadband > 1000)
      return Error{"energy.deadband", "must be in 0..1000 cm^3", deadband};
    return Ok{};
  }
};

/// Energy drawn so far, by consumer [J].
struct EnergyUse {
  double pump = 0;   ///< pumping out and the valve of pumping in
  double drive = 0;  ///< moving-mass drive (net of regeneration)
  double hotel = 0;
  double total() const noexcept { return pump + drive + hotel; }
};

/// Accumulates EnergyUse over trace rows fed in time order (no allocation).
class EnergyAccumulator {
 public:
  /// m_p: the moving mass [kg]; g [m/s^2]; kg_per_cm3: ballast mass of a cm^3 (rho 1e-6).
  EnergyAccumulator(const EnergyModel& model, double m_p, double g,
                    double kg_per_cm3 = 1.025e-3) noexcept
      : e_(model),
        m_p_(m_p),
        g_(g),
        half_play_(0.5 * model.deadband * kg_per_cm3),
        valve_j_per_kg_(model.valve_power / (model.valve_rate * kg_per_cm3)),
        half_g_(0.5 * g),
        skip_resisted_(!model.regeneration && m_p > 0 && g > 0) {}

  /// The interval from the previous row to r: the commands of the previous row were held over it.
  void add(const TraceRow& r) noexcept {
    const double m_b = r.x[state::m_b], z = r.x[state::z], r_p1 = r.x[state::r_p1];
    const double theta = r.x[state::theta];
    if (!has_prev_) {  // the engine's ballast starts at m_b
      prev_ = {r.t, m_b, z, r_p1, theta, r.w1 + r.delta1, m_b};
      has_prev_ = true;
      return;
    }
    // The engine's ballast: m_b through the play (it moves only when m_b pushes it).
    const double m_engine = std::clamp(prev_.m_engine, m_b - half_play_, m_b + half_play_);
    const double dm = m_engine - prev_.m_engine;
    if (dm < 0) {
      const double z_mean = std::max(0.0, 0.5 * (z + prev_.z));
      use_.pump += g_ * z_mean * (-dm) / e_.pump_efficiency;  // (rho g z) (dm / rho) / eta
    } else if (dm > 0) {
      use_.pump += valve_j_per_kg_ * dm;  // valve_power x the time dV / valve_rate
    }
    const double dr = r_p1 - prev_.r_p1;
    const double theta_mean = 0.5 * (theta + prev_.theta);
    const double r_p1_ddot = prev_.r_p1_ddot;
    use_.hotel += e_.hotel_power * (r.t - prev_.t);
    prev_ = {r.t, m_b, z, r_p1, theta, r.w1 + r.delta1, m_engine};
    if (skip_resisted_ && resisted(dr, theta_mean, r_p1_ddot)) return;
    const double force = m_p_ * (r_p1_ddot + g_ * std::sin(theta_mean));
    const double work = force * dr;
    if (work > 0)
      use_.drive += work / e_.drive_efficiency;
    else if (e_.regeneration)
      use_.drive += e_.regeneration_efficiency * work;
  }

  const EnergyUse& use() const noexcept { return use_; }

 private:
  /// What one interval needs of a row (the held command: w1 + delta1, the mass's acceleration).
  struct Sample {
    double t, m_b, z, r_p1, theta, r_p1_ddot, m_engine;
  };

  /// F dr <= 0 for certain, without sin(theta) (m_p, g > 0): no travel, or the rail's share of
  /// the weight outweighs the inertia (|g sin(theta)| >= (2 / pi) g |theta| > |r_p1_ddot| on
  /// |theta| <= pi / 2, far beyond rounding) and the travel is against it. Without regeneration
  /// such an interval draws nothing: the sin() (the most of this bill) is left out.
  bool resisted(double dr, double theta, double r_p1_ddot) const noexcept {
    if (dr == 0) return true;
    return std::abs(theta) <= 1.5707963267948966 &&
           std::abs(r_p1_ddot) < half_g_ * std::abs(theta) && (theta > 0) != (dr > 0);
  }

  EnergyModel e_;
  double m_p_, g_, half_play_, valve_j_per_kg_, half_g_;
  bool skip_resisted_;  ///< resisted intervals cost nothing (no regeneration)
  Sample prev_{};
  bool has_prev_ = false;
  EnergyUse use_{};
};

}  // namespace aug::sim

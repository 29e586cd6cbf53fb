// SPDX-License-Identifier: MIT
#pragma once
// The glider's actuators as part of the simulated world (docs/actuators.md). "ideal": the
// controller's commands [w1, u_b] act on the plant as they are (the paper's idealisation, the
// default). "servo": what a vehicle has (a Slocum's, as modelled in smerckel/glidersim):
//  - the moving-mass drive is a position servo at constant speed: it starts when its setpoint is
//    more than a deadband away, runs at mass_speed until it reaches the setpoint and stops; an
//    optional backlash gap lies between the drive and the mass;
//  - the pump is an on/off device at a depth-dependent rate (a table in cm^3/s): it starts when
//    the ballast setpoint is more than a volume deadband away and runs until it reaches it,
//    within the tank's range.
// The servo's setpoints are what the structure asks of the vehicle: ControlSample::r_p1_ref (the
// cascade's filtered mass reference r_ref, or a sampled outer law's command) and the ballast
// reference m_b_d (the guidance's if guided). The drive's motion reaches the plant as the
// acceleration w1 that takes the mass from its speed to the drive's over one sample (bounded by the
// drive speed), the pump as u_b.

#include <algorithm>
#include <cmath>
#include <vector>

#include "aug/core/result.hpp"
#include "aug/model/state.hpp"

namespace aug::sim {

enum class ActuatorModel { ideal, servo };

/// One point of the pump's rate table: the rate [cm^3/s] at a depth [m] (linear in between,
/// constant beyond the ends).
struct PumpRatePoint {
  double depth = 0;
  double rate = 0;
};

struct ActuatorSpec {
  ActuatorModel model = ActuatorModel::ideal;
  // The moving-mass drive (servo).
  double mass_speed = 2.54e-3;  ///< constant drive speed [m/s] (Slocum: 0.1 in/s)
  double mass_deadband = 1e-3;  ///< the drive starts when |setpoint - position| > this [m]
  double mass_backlash = 0;     ///< total gap between drive and mass [m]
  double r_p1_max = 0.025;      ///< drive range |r| <= r_p1_max [m]
  // The pump (servo).
  std::vector<PumpRatePoint> pump_rates{{0.0, 32.0}};  ///< rate vs depth [m, cm^3/s]
  double pump_deadband = 10;                           ///< volume deadband [cm^3]
  double m_b_min = 0, m_b_max = 2;                     ///< tank range [kg]

  bool servo() const noexcept { return model == ActuatorModel::servo; }

  /// The pump rate at depth z [cm^3/s].
  double pump_rate(double z) const noexcept {
    const auto& t = pump_rates;
    if (t.empty()) return 0;
    if (z <= t.front().depth) return t.front().rate;
    for (std::size_t i = 1; i < t.size(); ++i)
      if (z <= t[i].depth) {
        const double s = (z - t[i - 1].depth) / (t[i].depth - t[i - 1].depth);
        return t[i - 1].rate + s * (t[i].rate - t[i - 1].rate);
      }
    return t.back().rate;
  }

  [[nodiscard]] Status validate() const noexcept {
    if (!servo()) return Ok{};
    if (!std::isfinite(mass_speed) || !(mass_speed > 0))
      return Error{"actuators.mass_speed", "must be > 0", mass_speed};
    if (!std::isfinite(mass_deadband) || mass_deadband < 0)
      return Error{"actuators.mass_deadband", "must be >= 0", mass_deadband};
    if (!std::isfinite(mass_backlash) || mass_backlash < 0)
      return Error{"actuators.mass_backlash", "must be >= 0", mass_backlash};
    if (!std::isfinite(r_p1_max) || !(r_p1_max > 0))
      return Error{"actuators.r_p1_max", "must be > 0", r_p1_max};
    if (!(mass_backlash < r_p1_max))
      return Error{"actuators.mass_backlash", "must be below the range r_p1_max", mass_backlash,
                   true, r_p1_max};
    if (!std::isfinite(pump_deadband) || pump_deadband < 0)
      return Error{"actuators.pump_deadband", "must be >= 0", pump_deadband};
    if (pump_rates.empty()) return Error{"actuators.pump_rate", "needs at least one point", 0.0};
    double previous = -1;
    for (const auto& p : pump_rates) {
      if (!std::isfinite(p.depth) || p.depth < 0)
        return Error{"actuators.pump_rate.depth", "must be >= 0", p.depth};
      if (!(p.depth > previous))
        return Error{"actuators.pump_rate.depth", "must increase from point to point", p.depth};
      previous = p.depth;
      if (!std::isfinite(p.rate) || !(p.rate > 0))
        return Error{"actuators.pump_rate.rate", "must be > 0", p.rate};
    }
    if (!std::isfinite(m_b_min) || !std::isfinite(m_b_max) || !(m_b_min < m_b_max))
      return Error{"actuators.m_b_max", "must exceed m_b_min", m_b_max, true, m_b_min};
    return Ok{};
  }
};

/// The servo actuators' own state (the drive position, which device runs which way) and the
/// input they apply over one sample. Per-sample work only: no allocation.
class ServoActuators {
 public:
  using State = GliderState<double>;
  using Input = GliderInput<double>;

  /// The drive starts where the mass is, both devices stopped.
  void reset(const State& x) noexcept {
    q_ = x[state::r_p1];
    mass_dir_ = 0;
    pump_dir_ = 0;
    started_ = true;
  }
  bool started() const noexcept { return started_; }
  double drive_position() const noexcept { return q_; }
  int mass_direction() const noexcept { return mass_dir_; }
  int pump_direction() const noexcept { return pump_dir_; }

  /// The input [w1, u_b] over the next sample of length dt, for the setpoints r_set [m] and
  /// m_b_set [kg], at state x; `kg_per_cm3` converts the pump's volumes to ballast mass.
  Input apply(const ActuatorSpec& a, const State& x, double r_set, double m_b_set, double dt,
              double kg_per_cm3) noexcept {
    if (!started_) reset(x);
    Input u = Input::Zero();
    // Moving-mass drive: on beyond the deadband, runs until it reaches the setpoint.
    const double r_max = a.r_p1_max;
    // A goal at the very end is held one sample's travel short of it: the mass takes the drive's
    // speed change over one sample and would land up to half of that past the drive.
    const double end = r_max - a.mass_speed * dt;
    const double r_goal = std::clamp(std::isfinite(r_set) ? r_set : q_, -end, end);
    const double e = r_goal - q_;
    if (mass_dir_ == 0 && std::abs(e) > a.mass_deadband) mass_dir_ = e > 0 ? 1 : -1;
    double q_next = q_;
    if (mass_dir_ != 0) {
      const double step = a.mass_speed * dt;
      if (mass_dir_ * e <= step) {  // reaches (or has passed) the setpoint within this sample
        if (mass_dir_ * e > 0) q_next = r_goal;
        mass_dir_ = 0;
      } else {
        q_next = q_ + mass_dir_ * step;
      }
    }
    q_ = q_next;
    // The mass follows the drive within the backlash gap; w1 takes its speed to the one that
    // lands it there, never faster than the drive.
    const double half_gap = a.mass_backlash / 2;
    const double r = x[state::r_p1];
    const double r_next =
        std::clamp(std::clamp(r, q_next - half_gap, q_next + half_gap), -r_max, r_max);
    const double v = std::clamp((r_next - r) / dt, -a.mass_speed, a.mass_speed);
    u[input::w1] = (v - x[state::r_p1_dot]) / dt;

    // Pump: on beyond the deadband, runs at its rate until it reaches the setpoint (in the tank).
    const double m_b = x[state::m_b];
    const double goal = std::clamp(std::isfinite(m_b_set) ? m_b_set : m_b, a.m_b_min, a.m_b_max);
    const double eb = goal - m_b;
    if (pump_dir_ == 0 && std::abs(eb) > a.pump_deadband * kg_per_cm3) pump_dir_ = eb > 0 ? 1 : -1;
    if (pump_dir_ != 0) {
      const double rate = a.pump_rate(x[state::z]) * kg_per_cm3;  // [kg/s]
      if (pump_dir_ * eb <= rate * dt) {
        u[input::u_b] = pump_dir_ * eb > 0 ? eb / dt : 0.0;
        pump_dir_ = 0;
      } else {
        u[input::u_b] = pump_dir_ * rate;
      }
    }
    return u;
  }

 private:
  double q_ = 0;  ///< drive position [m]
  int mass_dir_ = 0, pump_dir_ = 0;
  bool started_ = false;
};

}  // namespace aug::sim

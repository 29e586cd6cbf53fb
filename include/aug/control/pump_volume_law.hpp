// SPDX-License-Identifier: MIT
#pragma once
// The pump commanded to a volume at the autopilot's cycle (docs/autopilot-rate.md), as a
// glider's pump is flown: an on/off device driven to a set ballast, not a rate loop. When the
// measured ballast is farther than the hysteresis h from its setpoint m_b_d the pump starts
// toward it, at u_b_max or at the rate that lands on it within the sample, and it stops once the
// measured error reaches zero or changes sign; it starts again only beyond h. With h a few times
// the ballast sensor's noise the noise does not start it: a rate law's gain times the noise
// reverses the pump at every sample instead.

#include "aug/core/result.hpp"

namespace aug::control {

template <class Scalar>
class PumpVolumeLaw {
 public:
  /// One cycle of length dt [s]: the ballast rate [kg/s] for the error e = m_b - m_b_d [kg]
  /// (finite), within |u_b| <= u_b_max and no pumping in at or beyond m_b_max nor out at or
  /// below m_b_min.
  [[nodiscard]] Scalar update(Scalar m_b, Scalar e, Scalar dt, Scalar hysteresis, Scalar u_b_max,
                              Scalar m_b_min, Scalar m_b_max) noexcept {
    const Scalar abs_e = e < Scalar(0) ? -e : e;
    if (direction_ == 0 && abs_e > hysteresis) direction_ = e > Scalar(0) ? -1 : 1;
    // Reached (or passed) the setpoint, or the tank is at its end in this direction.
    if (direction_ * e >= Scalar(0) || (direction_ > 0 && m_b >= m_b_max) ||
        (direction_ < 0 && m_b <= m_b_min))
      direction_ = 0;
    if (direction_ == 0) return Scalar(0);
    const Scalar landing = abs_e / dt;
    return Scalar(direction_) * (landing < u_b_max ? landing : u_b_max);
  }

  /// +1 pumping in (ballast up), -1 out, 0 off.
  int direction() const noexcept { return direction_; }
  void reset() noexcept { direction_ = 0; }

 private:
  int direction_ = 0;
};

}  // namespace aug::control

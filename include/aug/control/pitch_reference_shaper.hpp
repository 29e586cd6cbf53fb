// SPDX-License-Identifier: MIT
#pragma once
// Pitch reference shaping: turns a step (or any piecewise-constant target) in theta_d into a
// smooth theta_d(t) with theta_d_dot and theta_d_ddot, the PitchReference the pitch loops track.
// A third-order filter in nested-saturation form,
//   rate_c = sat(omega / 3 (target - theta_d), rate_max)
//   acc_c  = sat(omega (rate_c - theta_d_dot), accel_max)
//   jerk   = 3 omega (acc_c - theta_d_ddot),
// is, away from the limits, the critically damped filter with a triple pole at -omega (no
// overshoot); on a large step it ramps at |theta_d_dot| <= rate_max with |theta_d_ddot| <=
// accel_max (both also clamped after each step, so the bounds hold exactly in the sampled form).
// The bounds keep the angle of attack small: the hull can only turn its flight path as fast as
// lift builds up, so alpha grows with the pitch rate (docs/cascade.md, "Reference shaping").
// No heap, no exceptions; float or double.

#include "aug/control/pitch_controller.hpp"
#include "aug/core/result.hpp"

namespace aug::control {

template <class Scalar>
struct PitchReferenceShaperParams {
  // Defaults (docs/cascade.md, measured with the designed cascade, hydrodynamics x0.7..1.3):
  // alpha <= 7.7 deg on -25 -> +25 deg and <= 11.2 deg on +-40 deg reversals.
  Scalar omega = Scalar(1);  ///< bandwidth of the linear part [rad/s]
  Scalar rate_max = Scalar(8 * 3.14159265358979323846 / 180);   ///< |theta_d_dot| [rad/s]
  Scalar accel_max = Scalar(4 * 3.14159265358979323846 / 180);  ///< |theta_d_ddot| [rad/s^2]

  Status validate() const noexcept {
    using aug::detail::is_finite;
    if (!is_finite(omega) || !(omega > Scalar(0)))
      return Error{"omega", "must be positive and finite", static_cast<double>(omega)};
    if (!is_finite(rate_max) || !(rate_max > Scalar(0)))
      return Error{"rate_max", "must be positive and finite", static_cast<double>(rate_max)};
    if (!is_finite(accel_max) || !(accel_max > Scalar(0)))
      return Error{"accel_max", "must be positive and finite", static_cast<double>(accel_max)};
    // Leaving the rate limit, the rate loop asks for omega / 3 * rate_max of deceleration; with
    // less available the reference overshoots its target.
    if (accel_max < omega * rate_max / Scalar(3))
      return Error{"accel_max", "must be >= omega * rate_max / 3 (else the reference overshoots)",
                   static_cast<double>(accel_max), true, static_cast<double>(omega * rate_max / 3)};
    return Ok{};
  }
};

template <class Scalar>
class PitchReferenceShaper {
 public:
  using Params = PitchReferenceShaperParams<Scalar>;

  PitchReferenceShaper() = default;

  static Result<PitchReferenceShaper> create(const Params& p) noexcept {
    const Status st = p.validate();
    if (!st) return st.error();
    PitchReferenceShaper s;
    s.p_ = p;
    return s;
  }

  /// Starts at rest at theta0 (e.g. the measured pitch) [rad].
  void reset(Scalar theta0) noexcept {
    r_ = {theta0, Scalar(0), Scalar(0)};
    fault_ = false;
  }

  /// One sample of length dt towards `target` [rad]; returns the new reference. A non-finite
  /// target or dt <= 0 leaves the state unchanged and raises the (sticky) fault flag.
  PitchReference<Scalar> step(Scalar target, Scalar dt) noexcept {
    using aug::detail::is_finite;
    if (!is_finite(target) || !is_finite(dt) || !(dt > Scalar(0))) {
      fault_ = true;
      return r_;
    }
    const Scalar rate_c = clamp(p_.omega / Scalar(3) * (target - r_.theta_d), p_.rate_max);
    const Scalar acc_c = clamp(p_.omega * (rate_c - r_.theta_d_dot), p_.accel_max);
    const Scalar jerk = Scalar(3) * p_.omega * (acc_c - r_.theta_d_ddot);
    // Semi-implicit Euler (acceleration, rate, angle), each clamped to its bound.
    Scalar acc = clamp(r_.theta_d_ddot + dt * jerk, p_.accel_max);
    Scalar rate = r_.theta_d_dot + dt * acc;
    if (rate > p_.rate_max || rate < -p_.rate_max) {
      rate = clamp(rate, p_.rate_max);
      acc = Scalar(0);  // pinned at the rate limit: no acceleration beyond it
    }
    r_.theta_d += dt * rate;
    r_.theta_d_dot = rate;
    r_.theta_d_ddot = acc;
    return r_;
  }

  const PitchReference<Scalar>& reference() const noexcept { return r_; }
  const Params& params() const noexcept { return p_; }
  bool fault() const noexcept { return fault_; }

 private:
  static Scalar clamp(Scalar v, Scalar m) noexcept { return v > m ? m : (v < -m ? -m : v); }

  Params p_{};
  PitchReference<Scalar> r_{};
  bool fault_ = false;
};

}  // namespace aug::control

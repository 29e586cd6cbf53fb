// SPDX-License-Identifier: MIT
#pragma once
// Output limits and anti-windup for the super-twisting algorithms (docs/control.md,
// "Actuator saturation"): the output v is clamped to [v_min, v_max], the integral z is not
// advanced in the direction that drives v further into the limit (conditional integration), and
// |z| <= z_max. Infinite limits (the default) mean "no limit".

#include <limits>

#include "aug/core/result.hpp"

namespace aug::control {

/// Which limit the unclamped output hit on the last evaluation.
enum class Saturation { none, lower, upper };

template <class Scalar>
struct OutputLimits {
  Scalar v_min = -std::numeric_limits<Scalar>::infinity();
  Scalar v_max = std::numeric_limits<Scalar>::infinity();
  /// Bound on |z|. z estimates minus the matched perturbation, so keep it above that bound.
  Scalar z_max = std::numeric_limits<Scalar>::infinity();

  Status validate() const noexcept {
    if (v_min != v_min) return Error{"v_min", "must not be NaN", static_cast<double>(v_min)};
    if (v_max != v_max) return Error{"v_max", "must not be NaN", static_cast<double>(v_max)};
    if (!(v_min <= v_max)) {
      return Error{"v_max", "must not be below v_min", static_cast<double>(v_max), true,
                   static_cast<double>(v_min)};
    }
    if (!(z_max > Scalar(0))) {
      return Error{"z_max", "must be positive (infinity for no bound)", static_cast<double>(z_max)};
    }
    return Ok{};
  }

  Saturation classify(Scalar v) const noexcept {
    return v > v_max ? Saturation::upper : (v < v_min ? Saturation::lower : Saturation::none);
  }

  Scalar clamp_output(Scalar v) const noexcept {
    return v > v_max ? v_max : (v < v_min ? v_min : v);
  }

  Scalar clamp_z(Scalar z) const noexcept { return z > z_max ? z_max : (z < -z_max ? -z_max : z); }

  /// Conditional integration: true when a change dz of z would push v further into the limit.
  /// (v = p + z with dv/dz = +1, so the saturating direction of z is the saturated side of v.)
  static bool blocks(Saturation saturation, Scalar dz) noexcept {
    return (saturation == Saturation::upper && dz > Scalar(0)) ||
           (saturation == Saturation::lower && dz < Scalar(0));
  }
};

}  // namespace aug::control

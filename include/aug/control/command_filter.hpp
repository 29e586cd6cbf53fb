// SPDX-License-Identifier: MIT
#pragma once
// Second-order command filter with a rate limit: turns the outer loop's moving-mass position
// command r_c (continuous, but not Lipschitz) into a reference r_ref that is twice
// differentiable, so the inner sliding loop never has to differentiate a super-twisting output:
//   r_ref_ddot = omega_f^2 (r_c - r_ref) - 2 zeta omega_f r_ref_dot,   |r_ref_dot| <= rate_max.

#include <limits>

#include "aug/core/result.hpp"

namespace aug::control {

template <class Scalar>
struct CommandFilterParams {
  Scalar omega_f = Scalar(4);                                 ///< natural frequency [rad/s]
  Scalar zeta = Scalar(1);                                    ///< damping ratio (1: no overshoot)
  Scalar rate_max = std::numeric_limits<Scalar>::infinity();  ///< |r_ref_dot| bound [unit/s]

  Status validate() const noexcept {
    if (!aug::detail::is_finite(omega_f) || !(omega_f > Scalar(0)))
      return Error{"omega_f", "must be positive and finite", static_cast<double>(omega_f)};
    if (!aug::detail::is_finite(zeta) || !(zeta > Scalar(0)))
      return Error{"zeta", "must be positive and finite", static_cast<double>(zeta)};
    if (!(rate_max > Scalar(0)))
      return Error{"rate_max", "must be > 0 (infinity for none)", static_cast<double>(rate_max)};
    return Ok{};
  }
};

/// Filter state and its derivative.
template <class Scalar>
struct FilterState {
  Scalar r{};      ///< r_ref
  Scalar r_dot{};  ///< r_ref_dot
};

template <class Scalar>
class CommandFilter {
 public:
  CommandFilter() = default;
  explicit CommandFilter(const CommandFilterParams<Scalar>& p) noexcept : p_(p) {}

  /// r_ref_ddot at filter state s for command r_c; zero acceleration past the rate limit.
  Scalar acceleration(const FilterState<Scalar>& s, Scalar r_c) const noexcept {
    const Scalar a =
        p_.omega_f * p_.omega_f * (r_c - s.r) - Scalar(2) * p_.zeta * p_.omega_f * s.r_dot;
    if ((s.r_dot >= p_.rate_max && a > Scalar(0)) || (s.r_dot <= -p_.rate_max && a < Scalar(0)))
      return Scalar(0);
    return a;
  }

  /// Sampled form: semi-implicit Euler over dt (speed first, then position), speed clamped.
  FilterState<Scalar> step(const FilterState<Scalar>& s, Scalar r_c, Scalar dt) const noexcept {
    FilterState<Scalar> n;
    n.r_dot = clamp_rate(s.r_dot + dt * acceleration(s, r_c));
    n.r = s.r + dt * n.r_dot;
    return n;
  }

  Scalar clamp_rate(Scalar v) const noexcept {
    return v > p_.rate_max ? p_.rate_max : (v < -p_.rate_max ? -p_.rate_max : v);
  }

  const CommandFilterParams<Scalar>& params() const noexcept { return p_; }

 private:
  CommandFilterParams<Scalar> p_{};
};

}  // namespace aug::control

// SPDX-License-Identifier: MIT
#pragma once
// The nonlinear injection terms of the super-twisting family (docs/control.md,
// "The algorithms"; paper Eqs. 41-42 and 47-48):
//   sign(s)          with sign(0) = 0,
//   phi1(s) = |s|^(1/2) sign(s) + k3 s,
//   phi2(s) = (1/2) sign(s) + (3/2) k3 |s|^(1/2) sign(s) + k3^2 s   (= phi1'(s) phi1(s)).
// k3 = 0 gives the classic super-twisting terms |s|^(1/2) sign(s) and sign(s)/2.

#include <cmath>

namespace aug::control {

/// sign(s) with sign(0) = 0 (and sign(NaN) = 0; callers check finiteness first).
template <class Scalar>
constexpr Scalar sign(Scalar s) noexcept {
  return s > Scalar(0) ? Scalar(1) : (s < Scalar(0) ? Scalar(-1) : Scalar(0));
}

/// |s|^(1/2) sign(s).
template <class Scalar>
Scalar signed_sqrt(Scalar s) noexcept {
  return std::sqrt(std::abs(s)) * sign(s);
}

/// phi1(s) = |s|^(1/2) sign(s) + k3 s (Eq. 47).
template <class Scalar>
Scalar phi1(Scalar s, Scalar k3 = Scalar(0)) noexcept {
  return signed_sqrt(s) + k3 * s;
}

/// phi2(s) = (1/2) sign(s) + (3/2) k3 |s|^(1/2) sign(s) + k3^2 s (Eq. 48).
template <class Scalar>
Scalar phi2(Scalar s, Scalar k3 = Scalar(0)) noexcept {
  return Scalar(0.5) * sign(s) + Scalar(1.5) * k3 * signed_sqrt(s) + k3 * k3 * s;
}

}  // namespace aug::control

// SPDX-License-Identifier: MIT
#pragma once
// The steady-state glide relations for a given pitch (the steady flight model of the glider
// literature, docs/model.md "Steady glide at a given pitch"): the trim's balance of lift, drag and
// net weight (aug/model/trim.hpp) solved for the glide angle xi at which theta = xi + alpha(xi),
//     alpha(xi) = -(2 / K_L) (K_D0 c + K_L0) / (1 + sqrt(1 - q)),  c = cot(xi),
//     q = 4 (K_D / K_L^2) c (K_D0 c + K_L0)
//     V^2 = m_em g / (cos(xi) (K_L0 + K_L alpha) - sin(xi) (K_D0 + K_D alpha^2)).
// No steady glide (|theta| shallower than the polar allows, or m_em of the wrong sign): V = 0.

#include <cmath>
#include <limits>

#include "aug/model/parameters.hpp"
#include "aug/model/trim.hpp"

namespace aug {

template <class Scalar>
struct SteadyGlide {
  Scalar alpha = Scalar(0);  ///< angle of attack [rad]
  Scalar xi = Scalar(0);     ///< glide-path angle [rad], < 0 dives
  Scalar V = Scalar(0);      ///< speed through the water [m/s]; 0: no steady glide
  bool flying = false;       ///< whether a steady glide exists

  Scalar z_dot() const noexcept { return -V * std::sin(xi); }  ///< depth rate, down positive
};

/// The trim's angle of attack for glide angle xi (trim.hpp's closed form); NaN if infeasible.
template <class Scalar>
Scalar trim_angle_of_attack(const Hydrodynamics<Scalar>& h, Scalar xi) noexcept {
  const Scalar cot = Scalar(1) / std::tan(xi);
  const Scalar q = Scalar(4) * (h.K_D / (h.K_L * h.K_L)) * cot * (h.K_D0 * cot + h.K_L0);
  if (!(q <= Scalar(1))) return std::numeric_limits<Scalar>::quiet_NaN();
  return -(Scalar(2) / h.K_L) * (h.K_D0 * cot + h.K_L0) / (Scalar(1) + std::sqrt(Scalar(1) - q));
}

/// The steady glide at pitch theta with net buoyancy m_em [kg] (heavy positive) and gravity g.
/// Bisection on xi between the steepest glide and the shallowest the polar allows (60 halvings:
/// deterministic, allocation-free). Valid for K_L0 = 0 polars and |theta| < 90 deg.
template <class Scalar>
SteadyGlide<Scalar> steady_glide(const Hydrodynamics<Scalar>& h, Scalar m_em, Scalar g,
                                 Scalar theta) noexcept {
  SteadyGlide<Scalar> s;
  const Scalar sign = theta < Scalar(0) ? Scalar(-1) : Scalar(1);
  // A dive needs a heavy glider, a climb a light one.
  if (!(sign * m_em < Scalar(0)) || theta == Scalar(0)) return s;
  const Scalar half_pi = Scalar(1.57079632679489661923);
  const Scalar xi_min = std::abs(shallowest_glide_angle(h, sign));
  // On a dive theta(xi) = xi + alpha(xi) falls monotonically as |xi| grows from xi_min (alpha
  // largest) to 90 deg (alpha 0); sign * theta rises. The branch is chosen by the pitch's sign.
  Scalar lo = xi_min * Scalar(1.0000001), hi = half_pi * Scalar(0.999999);  // |xi|
  const auto theta_of = [&](Scalar a_xi) {  // sign * theta at |xi| = a_xi
    const Scalar xi = sign * a_xi;
    return sign * (xi + trim_angle_of_attack(h, xi));
  };
  const Scalar th = std::abs(theta);
  if (!(theta_of(lo) < th)) return s;  // shallower than any steady glide: stalled
  if (!(theta_of(hi) > th)) return s;
  for (int i = 0; i < 60; ++i) {
    const Scalar mid = Scalar(0.5) * (lo + hi);
    if (theta_of(mid) < th)
      lo = mid;
    else
      hi = mid;
  }
  s.xi = sign * Scalar(0.5) * (lo + hi);
  s.alpha = trim_angle_of_attack(h, s.xi);
  const Scalar denom = std::cos(s.xi) * (h.K_L0 + h.K_L * s.alpha) -
                       std::sin(s.xi) * (h.K_D0 + h.K_D * s.alpha * s.alpha);
  const Scalar V2 = m_em * g / denom;
  if (!(V2 > Scalar(0))) return s;
  s.V = std::sqrt(V2);
  s.flying = true;
  return s;
}

}  // namespace aug

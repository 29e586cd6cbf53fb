// SPDX-License-Identifier: MIT
#pragma once
// State-dependent perturbation bounds for the variable-gain super-twisting algorithm
// (Davila, Moreno & Fridman 2010; variable_gain_super_twisting.hpp), for a loop of the glider:
//   g1(x) = g1 + g1_theta |theta| + g1_omega2 |omega2| + g1_m_b |m_b|
//   g2(x) = g2 + g2_theta |theta| + g2_omega2 |omega2| + g2_m_b |m_b|
// with g1, g2 the constant part (VariableGainSuperTwistingParams::bounds). In the DMF
// decomposition s_dot = -k1 phi1 + x2 + rho1, x2_dot = -k2 phi2 + rho2, x2 = z + d, a matched
// perturbation d goes into x2: rho1 = 0, rho2 = d_dot, so g1 = 0 and, since |phi2(s)| >= 1/2,
// g2 = 2 sup |d_dot|. The paper's delta1 = a1 theta sin(omega t) (theta_dot = omega2) has
//   |d delta1 / dt| <= a1 (|omega2| + omega |theta|):  g2_omega2 = 2 a1, g2_theta = 2 a1 omega;
// delta2 = a2 m_b sin(omega t) with m_b_dot = u_b + delta2, |u_b| <= u_b_max has
//   |d delta2 / dt| <= a2 u_b_max + a2 (a2 + omega) |m_b|:  g2 = 2 a2 u_b_max,
//   g2_m_b = 2 a2 (a2 + omega)   (docs/control.md "State-dependent bounds").

#include "aug/control/variable_gain_super_twisting.hpp"
#include "aug/model/state.hpp"

namespace aug::control {

/// Coefficients of the state-dependent part of one loop's perturbation bounds (all >= 0; all zero:
/// no model, the loop keeps its constant bounds).
template <class Scalar>
struct DisturbanceBoundModel {
  Scalar g1_theta{};   ///< per rad of |theta|
  Scalar g1_omega2{};  ///< per rad/s of |omega2|
  Scalar g1_m_b{};     ///< per kg of |m_b|
  Scalar g2_theta{};   ///< per rad of |theta|
  Scalar g2_omega2{};  ///< per rad/s of |omega2|
  Scalar g2_m_b{};     ///< per kg of |m_b|

  /// Any coefficient non-zero: the loop's bounds follow the state.
  bool active() const noexcept {
    return g1_theta != Scalar(0) || g1_omega2 != Scalar(0) || g1_m_b != Scalar(0) ||
           g2_theta != Scalar(0) || g2_omega2 != Scalar(0) || g2_m_b != Scalar(0);
  }

  /// Refuses a negative or non-finite coefficient, naming it ("g2_theta", ...).
  Status validate() const noexcept {
    Status st = detail::check_non_negative("g1_theta", g1_theta);
    if (st) st = detail::check_non_negative("g1_omega2", g1_omega2);
    if (st) st = detail::check_non_negative("g1_m_b", g1_m_b);
    if (st) st = detail::check_non_negative("g2_theta", g2_theta);
    if (st) st = detail::check_non_negative("g2_omega2", g2_omega2);
    if (st) st = detail::check_non_negative("g2_m_b", g2_m_b);
    return st;
  }

  /// g1(x), g2(x): the constant part plus the state terms.
  PerturbationBounds<Scalar> evaluate(const PerturbationBounds<Scalar>& constant,
                                      const GliderState<Scalar>& x) const noexcept {
    using std::abs;
    const Scalar th = abs(x[state::theta]), w = abs(x[state::omega2]), m = abs(x[state::m_b]);
    PerturbationBounds<Scalar> b;
    b.g1 = constant.g1 + g1_theta * th + g1_omega2 * w + g1_m_b * m;
    b.g2 = constant.g2 + g2_theta * th + g2_omega2 * w + g2_m_b * m;
    return b;
  }
};

}  // namespace aug::control

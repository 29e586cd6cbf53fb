// SPDX-License-Identifier: MIT
#pragma once
// The variable-gain cascade of data/scenarios/variable_gain_disturbance.toml [cascade.vgsta]:
// DMF design constants in every loop, state-dependent bounds of the paper's delta1, delta2 in the
// inner and buoyancy loops (docs/control.md "State-dependent bounds"), on the designed cascade.

#include "aug/control/cascade_presets.hpp"

namespace aug::test {

template <class S>
control::AlgorithmParams<S> dmf(S beta, S epsilon, S delta, S g2 = S(0)) {
  control::AlgorithmParams<S> a;
  a.kind = control::Algorithm::variable_gain;
  a.variable_gain.beta = beta;
  a.variable_gain.epsilon = epsilon;
  a.variable_gain.delta = delta;
  a.variable_gain.k3 = S(1);
  a.variable_gain.bounds.g2 = g2;
  return a;
}

/// delta1 = a1 theta sin(omega t), delta2 = a2 m_b sin(omega t): g2_theta = 2 a1 omega,
/// g2_omega2 = 2 a1 (inner); g2 = 2 a2 u_b_max, g2_m_b = 2 a2 (a2 + omega) (buoyancy).
template <class S>
control::CascadeParams<S> vgsta_cascade(double a1 = 5, double a2 = 0.1,
                                        double omega = 3.14159265358979323846) {
  auto p = control::designed_cascade<S>(control::Algorithm::generalized);
  p.outer = dmf(S(0.0584), S(0.02), S(0.6164384));
  p.inner = dmf(S(14), S(0.44), S(0.1));
  p.inner_bounds.g2_theta = S(2 * a1 * omega);
  p.inner_bounds.g2_omega2 = S(2 * a1);
  p.buoyancy.algorithm = dmf(S(1.2), S(0.11), S(0.1), S(2 * a2 * double(p.buoyancy.u_b_max)));
  p.buoyancy_bounds.g2_m_b = S(2 * a2 * (a2 + omega));
  return p;
}

}  // namespace aug::test

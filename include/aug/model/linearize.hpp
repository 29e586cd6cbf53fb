// SPDX-License-Identifier: MIT
#pragma once
// Linearisation around a trim: numerical Jacobians of the mass-locked glider and of the pitch
// law's zero dynamics (docs/model.md "Linearisation"). The zero dynamics show the paper law's
// weakness: with theta held by w1 = f1 / g1 the moving mass is a lightly damped, on the dive
// unstable, mode (about 14.7 rad/s).

#include <Eigen/Core>

#include "aug/model/glider.hpp"
#include "aug/model/trim.hpp"

namespace aug {

/// Central-difference Jacobian of f: R^N -> R^N at x0, step h (absolute, per component).
template <int N, class F>
Eigen::Matrix<double, N, N> numerical_jacobian(F&& f, const Eigen::Matrix<double, N, 1>& x0,
                                               double h = 1e-6) {
  Eigen::Matrix<double, N, N> J;
  for (int j = 0; j < N; ++j) {
    Eigen::Matrix<double, N, 1> xp = x0, xm = x0;
    xp[j] += h;
    xm[j] -= h;
    J.col(j) = (f(xp) - f(xm)) / (2 * h);
  }
  return J;
}

/// Jacobian of the 4 states `idx` of the glider's derivative, the other states held at `trim`
/// and the input chosen by `input(x)`.
template <class Input>
Eigen::Matrix4d reduced_jacobian(const GliderModel<double>& m, const GliderState<double>& trim,
                                 const int (&idx)[4], Input&& input) {
  auto f = [&](const Eigen::Vector4d& y) {
    GliderState<double> x = trim;
    for (int i = 0; i < 4; ++i)
      x[idx[i]] = y[i];
    const GliderState<double> dx = m.derivative(0, x, input(x));
    Eigen::Vector4d d;
    for (int i = 0; i < 4; ++i)
      d[i] = dx[idx[i]];
    return d;
  };
  Eigen::Vector4d y0;
  for (int i = 0; i < 4; ++i)
    y0[i] = trim[idx[i]];
  return numerical_jacobian<4>(f, y0);
}

/// Mass locked (w1 = 0, r_p1_dot = 0, m_b fixed): states [theta, omega2, v1, v3].
inline Eigen::Matrix4d locked_mass_jacobian(const GliderModel<double>& m,
                                            const GliderState<double>& trim) {
  const int idx[4] = {state::theta, state::omega2, state::v1, state::v3};
  return reduced_jacobian(m, trim, idx,
                          [](const GliderState<double>&) { return GliderInput<double>::Zero(); });
}

/// Zero dynamics of the pitch output under the acceleration input: theta = theta_trim and
/// omega2 = 0 held by w1 = f1 / g1; states [v1, v3, r_p1, r_p1_dot] (m_b fixed).
inline Eigen::Matrix4d pitch_zero_dynamics_jacobian(const GliderModel<double>& m,
                                                    const GliderState<double>& trim) {
  const int idx[4] = {state::v1, state::v3, state::r_p1, state::r_p1_dot};
  return reduced_jacobian(m, trim, idx, [&](const GliderState<double>& x) {
    const PitchSplit<double> split = m.pitch_split(x);
    return GliderInput<double>(split.f1 / split.g1, 0.0);  // keeps omega2_dot = 0
  });
}

}  // namespace aug

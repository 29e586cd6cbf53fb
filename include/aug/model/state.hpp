// SPDX-License-Identifier: MIT
#pragma once
// State and input vectors of the longitudinal glider (the paper's Eqs. 22-23), plus the glide
// path (x, z) appended so traces show where the glider goes.

#include <Eigen/Core>

namespace aug {

/// Positions in the state vector: x = [theta, omega2, v1, v3, r_p1, r_p1_dot, m_b, x, z].
namespace state {
enum Index : int {
  theta = 0,     ///< pitch, nose-up positive [rad]
  omega2 = 1,    ///< pitch rate [rad/s]
  v1 = 2,        ///< body-x velocity [m/s]
  v3 = 3,        ///< body-z velocity (down) [m/s]
  r_p1 = 4,      ///< moving-mass position, forward positive [m]
  r_p1_dot = 5,  ///< moving-mass speed [m/s]
  m_b = 6,       ///< variable ballast mass [kg]
  x = 7,         ///< horizontal position [m]
  z = 8,         ///< depth, down positive [m]
};
constexpr int size = 9;
constexpr int dynamic_size = 7;  ///< states that feed back into the dynamics (x, z do not)

/// The name of state i, as the trace columns and the scenario keys spell it.
constexpr const char* name(int i) noexcept {
  const char* const names[size] = {"theta",    "omega2", "v1", "v3", "r_p1",
                                   "r_p1_dot", "m_b",    "x",  "z"};
  return i >= 0 && i < size ? names[i] : "?";
}
}  // namespace state

/// Positions in the input vector u = [w1, u_b].
namespace input {
enum Index : int {
  w1 = 0,   ///< moving-mass acceleration r_p1_ddot [m/s^2]
  u_b = 1,  ///< ballast rate m_b_dot [kg/s]
};
constexpr int size = 2;
}  // namespace input

template <class Scalar>
using GliderState = Eigen::Matrix<Scalar, state::size, 1>;
template <class Scalar>
using GliderInput = Eigen::Matrix<Scalar, input::size, 1>;

}  // namespace aug

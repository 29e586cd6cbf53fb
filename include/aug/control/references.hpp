// SPDX-License-Identifier: MIT
#pragma once
// What the controllers are asked to track, and the disturbance a "known disturbance" controller
// is told about.

namespace aug::control {

/// theta_d and its first two derivatives [rad, rad/s, rad/s^2].
template <class Scalar>
struct PitchReference {
  Scalar theta_d{};
  Scalar theta_d_dot{};
  Scalar theta_d_ddot{};
};

/// m_b_d and its rate [kg, kg/s].
template <class Scalar>
struct BuoyancyReference {
  Scalar m_b_d{};
  Scalar m_b_d_dot{};
};

/// References of both channels.
template <class Scalar>
struct GliderReference {
  PitchReference<Scalar> pitch{};
  BuoyancyReference<Scalar> buoyancy{};
};

/// The disturbances a "known disturbance" controller is told about (paper's variant only).
template <class Scalar>
struct KnownDisturbance {
  Scalar delta1{};
  Scalar delta2{};
};

}  // namespace aug::control

// SPDX-License-Identifier: MIT
#pragma once
// The flight model of a glider whose pitch is imposed (the field-data flight model, docs/model.md
// "Prescribed pitch"): theta, omega2 and omega2_dot are given (from a measured pitch history), the
// moving mass is still, and the translational rows of GliderModel's 3x3 inertia system give
//     (m1 + m_p) v1_dot = X1 - m_p w1 - m_p r_p3 omega2_dot
//     (m3 + m_p) v3_dot = X3 + m_p r_p1_dot omega2 + m_p r_p1 omega2_dot
// with GliderModel::body_forces (the same model, not a second one; the pitch row is dropped
// because the measured pitch replaces it).

#include <cmath>

#include "aug/model/glider.hpp"

namespace aug {

/// d/dt of (v1, v3, x, z) with the pitch prescribed.
template <class Scalar>
struct TranslationalRates {
  Scalar v1_dot;
  Scalar v3_dot;
  Scalar x_dot;
  Scalar z_dot;
};

/// The translational accelerations of `model` at state x (theta and omega2 as imposed, in x) for
/// the imposed pitch acceleration omega2_dot and moving-mass acceleration w1.
template <class Scalar>
TranslationalRates<Scalar> prescribed_pitch_rates(
    const GliderModel<Scalar>& model, const GliderState<Scalar>& x, Scalar omega2_dot,
    Scalar w1 = Scalar(0), const WaterVelocity<Scalar>& water = {}) noexcept {
  const BodyForces<Scalar> f = model.body_forces(x, water);
  const auto& p = model.parameters();
  const Scalar mp = p.m_p, omega2 = x[state::omega2];
  const Scalar theta = x[state::theta], v1 = x[state::v1], v3 = x[state::v3];
  TranslationalRates<Scalar> r;
  r.v1_dot = (f.X1 - mp * w1 - mp * p.r_p3 * omega2_dot) / (model.m1(x) + mp);
  r.v3_dot = (f.X3 + mp * x[state::r_p1_dot] * omega2 + mp * x[state::r_p1] * omega2_dot) /
             (model.m3(x) + mp);
  r.x_dot = v1 * std::cos(theta) + v3 * std::sin(theta);
  r.z_dot = -v1 * std::sin(theta) + v3 * std::cos(theta);
  return r;
}

}  // namespace aug

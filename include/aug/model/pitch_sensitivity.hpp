// SPDX-License-Identifier: MIT
#pragma once
// The pitch acceleration at w1 = 0 and its sensitivity to the moving-mass position,
//   D = d omega2_dot / d r_p1,
// in closed form (docs/cascade.md "D in closed form"): the cascade's outer loop needs both every
// sample, and a central difference cost three accelerations() calls.
//
// omega2_dot(w1 = 0) = N / a with (GliderModel::accelerations; there factored)
//   N = M1 M3 Y - m_p m3 M1 r_p1 c - m_p M3 r_p3 X1 + m_p M1 r_p1 X3,  c = r_p1_dot omega2,
//   a = J2 M1 M3 + m_p m3 M1 r_p1^2 + m_p m1 M3 r_p3^2.
// m1, m3, M1, M3, c and X3 do not depend on r_p1; X1 and Y do through P_p3 = m_p (v3 - r_p1 omega2)
// and the gravity moment:
//   dX1/dr_p1 = m_p omega2^2,  dY/dr_p1 = -P_p1 omega2 + m_p r_p3 omega2^2 - m_p g cos(theta),
// so N is linear in r_p1 and D = (dN/dr_p1 - omega2_dot da/dr_p1) / a, da/dr_p1 = 2 m_p m3 M1 r_p1.

#include <cmath>

#include "aug/model/glider.hpp"

namespace aug {

template <class Scalar>
struct PitchSensitivity {
  Scalar omega2_dot;  ///< pitch acceleration at w1 = 0 [rad/s^2]
  Scalar D;           ///< d omega2_dot / d r_p1 at w1 = 0 [rad/(s^2 m)]
  Scalar g1;          ///< input gain of w1: omega2_dot = f1 - g1 w1 (GliderModel::pitch_split)
};

/// omega2_dot(w1 = 0), D and g1 at x in still water, from one body_forces() evaluation;
/// fl = GliderModel::flow(x) (or a FlowAnchor's).
template <class Scalar>
PitchSensitivity<Scalar> pitch_sensitivity(const GliderModel<Scalar>& model,
                                           const GliderState<Scalar>& x,
                                           const Flow<Scalar>& fl) noexcept {
  const auto& p = model.parameters();
  const BodyForces<Scalar> f = model.body_forces(x, fl);
  const Scalar omega2 = x[state::omega2];
  const Scalar r1 = x[state::r_p1], r1_dot = x[state::r_p1_dot];
  const Scalar mp = p.m_p, r3 = p.r_p3;
  const Scalar mass1 = model.m1(x), mass3 = model.m3(x);
  const Scalar M1 = mp + mass1, M3 = mp + mass3;
  const Scalar c = r1_dot * omega2;
  const Scalar a = model.determinant(x);

  // The same numerator as GliderModel::accelerations at w1 = 0 (tests pin the equality).
  const Scalar P1 = mp * r1, P3 = mp * r3;
  const Scalar N = M1 * (M3 * f.Y + P1 * (f.X3 - mass3 * c)) - P3 * M3 * f.X1;
  const Scalar omega2_dot = N / a;

  const Scalar P_p1 = mp * (x[state::v1] + r1_dot + r3 * omega2);
  const Scalar w2 = omega2 * omega2;
  const Scalar dX1 = mp * w2;
  const Scalar dY = -P_p1 * omega2 + mp * r3 * w2 - mp * p.g * fl.ct;
  const Scalar dN = M1 * M3 * dY - mp * mass3 * M1 * c - mp * M3 * r3 * dX1 + mp * M1 * f.X3;
  const Scalar da = Scalar(2) * mp * mass3 * M1 * r1;
  const Scalar g1 = mp * mass1 * M3 * r3 / a;
  return {omega2_dot, (dN - omega2_dot * da) / a, g1};
}

/// The same with x's flow computed here.
template <class Scalar>
PitchSensitivity<Scalar> pitch_sensitivity(const GliderModel<Scalar>& model,
                                           const GliderState<Scalar>& x) noexcept {
  return pitch_sensitivity(model, x, GliderModel<Scalar>::flow(x));
}

}  // namespace aug

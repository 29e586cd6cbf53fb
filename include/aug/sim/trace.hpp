#pragma once
// One row of a simulation trace: everything aug_sim writes per control sample (SI units, rad).

#include "aug/model/state.hpp"

namespace aug::sim {

struct TraceRow {
  double t = 0;                                         ///< [s]
  GliderState<double> x = GliderState<double>::Zero();  ///< theta .. z
  double m_em = 0, alpha = 0, xi = 0, V = 0;            ///< derived outputs [kg, rad, rad, m/s]
  double theta_ref = 0, m_em_ref = 0;                   ///< references [rad, kg]
  double w1 = 0, u_b = 0;         ///< controller commands, held until the next row [m/s^2, kg/s]
  double delta1 = 0, delta2 = 0;  ///< disturbances added to w1, u_b at t [m/s^2, kg/s]
  double s1 = 0, s2 = 0;          ///< sliding variables [rad/s, kg]
  double z1 = 0, z2 = 0;          ///< super-twisting integrals of the pitch and buoyancy loops
};

}  // namespace aug::sim

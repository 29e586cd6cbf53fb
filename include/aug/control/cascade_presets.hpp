// SPDX-License-Identifier: MIT
#pragma once
// Parameter presets of the cascade structure (docs/cascade.md).

#include "aug/control/cascade_controller.hpp"
#include "aug/control/paper_gains.hpp"

namespace aug::control {

/// The single-rate cascade as designed in docs/cascade.md (every loop at the update dt,
/// outer_decimation = 1; [actuators] of data/scenarios/nominal.toml, the mass commanded within
/// 90 % of its 0.1 m rail). VGSTW gains; the STW baseline drops the linear terms (k3 = 0, k2 / 2).
/// The shipped scenarios fly the multi-rate retune instead (outer_sample_time = 0.25 s: k_xi = 2,
/// outer k1 0.5 (VGSTW) / 0.3, k2 0.01 (STW), implicit buoyancy; docs/cascade.md "Multi-rate").
template <class Scalar>
CascadeParams<Scalar> designed_cascade(Algorithm kind) noexcept {
  const bool vgstw = kind != Algorithm::stw;
  const auto gains = [vgstw](Scalar k1, Scalar k2) {
    return vgstw ? vgstw_gains(k1, k2, Scalar(1)) : stw_gains(k1, k2);
  };
  CascadeParams<Scalar> p;
  p.c1 = Scalar(0.8);
  p.c_r = Scalar(10);
  p.k_xi = Scalar(5);
  p.filter.omega_f = Scalar(4);
  p.filter.rate_max = Scalar(0.05);
  p.outer = gains(Scalar(1), Scalar(0.1));
  p.inner = gains(Scalar(4), Scalar(16));
  p.buoyancy.algorithm = gains(Scalar(0.85), Scalar(0.7));
  p.r_p1_max = Scalar(0.09);
  p.w1_max = Scalar(4);
  p.buoyancy.u_b_max = Scalar(0.025);
  p.buoyancy.m_b_min = Scalar(0);
  p.buoyancy.m_b_max = Scalar(2);
  return p;
}

}  // namespace aug::control

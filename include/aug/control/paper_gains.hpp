// SPDX-License-Identifier: MIT
#pragma once
// The paper's gains: Table 3 of Mat-Noh et al. (2021), the VGSTW and STW gain rules
// (docs/control.md), and the paper's single-loop structure with those gains.

#include "aug/control/single_loop_controller.hpp"
#include "aug/control/super_twisting_algorithm.hpp"

namespace aug::control {

/// Pitch: c1, gamma11..13; net buoyancy: gamma21..23 (paper's symbols).
template <class Scalar>
struct Table3Gains {
  Scalar c1, gamma11, gamma12, gamma13;
  Scalar gamma21, gamma22, gamma23;
};

enum class PaperScenario { nominal, disturbance, parameter_variation };

template <class Scalar>
constexpr Table3Gains<Scalar> table3(PaperScenario s) noexcept {
  switch (s) {
    case PaperScenario::disturbance:
      return {Scalar(1.22), Scalar(20),    Scalar(12), Scalar(0.005),
              Scalar(1.5),  Scalar(0.001), Scalar(1)};
    case PaperScenario::parameter_variation:
      return {Scalar(1.98), Scalar(9),     Scalar(0.32), Scalar(0.001),
              Scalar(1.8),  Scalar(0.008), Scalar(1)};
    case PaperScenario::nominal:
      break;
  }
  return {Scalar(1.4), Scalar(9), Scalar(0.2), Scalar(0.01), Scalar(1.8), Scalar(0.008), Scalar(1)};
}

/// The paper's VGSTW: the generalised algorithm with constant gains k1, k2, k3 = gamma_i1..3.
template <class Scalar>
AlgorithmParams<Scalar> vgstw_gains(Scalar gamma1, Scalar gamma2, Scalar gamma3) noexcept {
  AlgorithmParams<Scalar> a;
  a.kind = Algorithm::generalized;
  a.generalized.k1 = gamma1;
  a.generalized.k2 = gamma2;
  a.generalized.k3 = gamma3;
  return a;
}

/// STW baseline (the paper gives none): the VGSTW gains without the linear terms,
/// k1 = gamma_i1, k2 = gamma_i2 / 2 (phi2 carries sign(s) / 2).
template <class Scalar>
AlgorithmParams<Scalar> stw_gains(Scalar gamma1, Scalar gamma2) noexcept {
  AlgorithmParams<Scalar> a;
  a.kind = Algorithm::stw;
  a.stw = vgstw_gains(gamma1, gamma2, Scalar(0)).generalized.classic_equivalent();
  return a;
}

/// The paper's single-loop structure with the Table 3 gains of a scenario: VGSTW
/// (Algorithm::generalized) or the STW baseline; no actuator limits (the paper has none).
template <class Scalar>
SingleLoopParams<Scalar> table3_single_loop(PaperScenario s, Algorithm kind) noexcept {
  const Table3Gains<Scalar> g = table3<Scalar>(s);
  const bool vgstw = kind != Algorithm::stw;
  SingleLoopParams<Scalar> p;
  p.pitch.c1 = g.c1;
  p.pitch.algorithm =
      vgstw ? vgstw_gains(g.gamma11, g.gamma12, g.gamma13) : stw_gains(g.gamma11, g.gamma12);
  p.buoyancy.algorithm =
      vgstw ? vgstw_gains(g.gamma21, g.gamma22, g.gamma23) : stw_gains(g.gamma21, g.gamma22);
  return p;
}

}  // namespace aug::control

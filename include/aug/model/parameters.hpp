#pragma once
// Physical parameters of the longitudinal glider model (Graver's sample glider), SI units.
// Sources and the corrections to the paper's Table 2 are listed in docs/model.md.

#include "aug/core/result.hpp"

namespace aug {

/// Hydrodynamic coefficients: L = (K_L0 + K_L alpha) V^2, D = (K_D0 + K_D alpha^2) V^2,
/// M_DL2 = (K_M0 + K_M alpha) V^2 + K_q1 omega2 + K_q2 omega2 |omega2|.
template <class Scalar>
struct Hydrodynamics {
  Scalar K_L0 = Scalar(0);     ///< lift at zero angle of attack [kg/m]
  Scalar K_L = Scalar(132.5);  ///< lift slope [kg/m/rad]
  Scalar K_D0 = Scalar(2.15);  ///< zero-lift drag [kg/m]
  Scalar K_D = Scalar(25);     ///< induced drag [kg/m/rad^2]
  Scalar K_M0 = Scalar(0);     ///< pitch moment at zero alpha [kg]
  Scalar K_M = Scalar(-100);   ///< pitch moment slope [kg/rad]
  Scalar K_q1 = Scalar(-50);   ///< linear rotational damping [kg m^2/s]; < 0 damps (paper: +50)
  Scalar K_q2 = Scalar(-50);   ///< quadratic rotational damping [kg m^2]; < 0 damps

  /// Every coefficient multiplied by `factor` (the parameter-variation scenario: 1.3).
  Hydrodynamics scaled(Scalar factor) const noexcept {
    Hydrodynamics h = *this;
    h.K_L0 *= factor;
    h.K_L *= factor;
    h.K_D0 *= factor;
    h.K_D *= factor;
    h.K_M0 *= factor;
    h.K_M *= factor;
    h.K_q1 *= factor;
    h.K_q2 *= factor;
    return h;
  }
};

/// Mass, inertia and geometry of the glider with one moving mass on the body x axis.
/// Defaults are Graver's sample glider (docs/model.md).
template <class Scalar>
struct GliderParameters {
  Scalar m_h = Scalar(40);     ///< hull mass [kg]
  Scalar m_p = Scalar(9);      ///< moving (point) mass, the paper's m-bar [kg]
  Scalar m_df = Scalar(50);    ///< displaced fluid mass [kg]
  Scalar m_f1 = Scalar(5);     ///< added mass along body x [kg] (paper's "50" is a typo)
  Scalar m_f3 = Scalar(70);    ///< added mass along body z [kg]
  Scalar J2 = Scalar(12);      ///< hull + added pitch inertia, without the moving mass [kg m^2]
  Scalar r_p3 = Scalar(0.05);  ///< fixed vertical offset of the moving mass, + is down [m]
  Scalar g = Scalar(9.81);     ///< gravitational acceleration [m/s^2]
  Hydrodynamics<Scalar> hydro{};

  /// Checks every field; the Error names the first bad one.
  Status validate() const noexcept {
    using detail::is_finite;
    struct Positive {
      const char* name;
      Scalar value;
    };
    const Positive positive[] = {{"m_h", m_h}, {"m_p", m_p}, {"m_df", m_df}, {"J2", J2}, {"g", g}};
    for (const auto& p : positive) {
      if (!is_finite(p.value) || !(p.value > Scalar(0)))
        return Error{p.name, "must be finite and > 0", double(p.value)};
    }
    const Positive non_negative[] = {{"m_f1", m_f1}, {"m_f3", m_f3}};
    for (const auto& p : non_negative) {
      if (!is_finite(p.value) || p.value < Scalar(0))
        return Error{p.name, "added mass must be finite and >= 0", double(p.value)};
    }
    if (!is_finite(r_p3)) return Error{"r_p3", "must be finite", double(r_p3)};
    const Positive coefficients[] = {
        {"K_L0", hydro.K_L0}, {"K_L", hydro.K_L}, {"K_D0", hydro.K_D0}, {"K_D", hydro.K_D},
        {"K_M0", hydro.K_M0}, {"K_M", hydro.K_M}, {"K_q1", hydro.K_q1}, {"K_q2", hydro.K_q2}};
    for (const auto& p : coefficients) {
      if (!is_finite(p.value)) return Error{p.name, "must be finite", double(p.value)};
    }
    if (!(hydro.K_L > Scalar(0))) return Error{"K_L", "lift slope must be > 0", double(hydro.K_L)};
    if (hydro.K_D0 < Scalar(0)) return Error{"K_D0", "drag must be >= 0", double(hydro.K_D0)};
    if (hydro.K_D < Scalar(0)) return Error{"K_D", "drag must be >= 0", double(hydro.K_D)};
    // With theta nose-up and omega2 = theta_dot, a positive coefficient feeds rotation back.
    if (hydro.K_q1 > Scalar(0))
      return Error{"K_q1", "must be <= 0 (damping; the paper's +50 is anti-damping)",
                   double(hydro.K_q1)};
    if (hydro.K_q2 > Scalar(0))
      return Error{"K_q2", "must be <= 0 (damping; the paper's +50 is anti-damping)",
                   double(hydro.K_q2)};
    return Ok{};
  }
};

}  // namespace aug

// SPDX-License-Identifier: MIT
#pragma once
// Physical parameters of the longitudinal glider model (Graver's sample glider), SI units.
// Sources and the corrections to the paper's Table 2 are listed in docs/model.md.

#include <cstddef>
#include <string_view>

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
  /// Ballast position forward of the centre of buoyancy along body x [m] (Graver's r_b1): its
  /// weight's moment pitches the hull as the pump moves ballast. 0: at the centre of buoyancy.
  Scalar r_b = Scalar(0);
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
    if (!is_finite(r_b)) return Error{"r_b", "must be finite", double(r_b)};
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

/// One field of GliderParameters in the table of parameter names: its name (exactly the field's
/// name, the key of the scenario files' [plant] and [model] tables), its SI unit, and the member
/// that holds it (a top-level field, or one of `hydro`'s coefficients).
template <class Scalar>
struct GliderParameterField {
  const char* name;
  const char* unit;
  Scalar GliderParameters<Scalar>::*top;       ///< the field, or nullptr for a coefficient of hydro
  Scalar Hydrodynamics<Scalar>::*coefficient;  ///< the coefficient of hydro, or nullptr

  constexpr Scalar& of(GliderParameters<Scalar>& p) const noexcept {
    return top ? p.*top : p.hydro.*coefficient;
  }
  constexpr const Scalar& of(const GliderParameters<Scalar>& p) const noexcept {
    return top ? p.*top : p.hydro.*coefficient;
  }
};

/// Number of GliderParameters fields (9 top-level + 8 hydrodynamic coefficients).
constexpr std::size_t kGliderParameterCount = 17;

/// The table of every GliderParameters field, in declaration order. The scenario reader, the
/// simulation's parameter events and the error reports all name parameters through it.
template <class Scalar>
inline constexpr GliderParameterField<Scalar> kGliderParameterFields[kGliderParameterCount] = {
    {"m_h", "kg", &GliderParameters<Scalar>::m_h, nullptr},
    {"m_p", "kg", &GliderParameters<Scalar>::m_p, nullptr},
    {"m_df", "kg", &GliderParameters<Scalar>::m_df, nullptr},
    {"m_f1", "kg", &GliderParameters<Scalar>::m_f1, nullptr},
    {"m_f3", "kg", &GliderParameters<Scalar>::m_f3, nullptr},
    {"J2", "kg m^2", &GliderParameters<Scalar>::J2, nullptr},
    {"r_p3", "m", &GliderParameters<Scalar>::r_p3, nullptr},
    {"g", "m/s^2", &GliderParameters<Scalar>::g, nullptr},
    {"r_b", "m", &GliderParameters<Scalar>::r_b, nullptr},
    {"K_L0", "kg/m", nullptr, &Hydrodynamics<Scalar>::K_L0},
    {"K_L", "kg/m/rad", nullptr, &Hydrodynamics<Scalar>::K_L},
    {"K_D0", "kg/m", nullptr, &Hydrodynamics<Scalar>::K_D0},
    {"K_D", "kg/m/rad^2", nullptr, &Hydrodynamics<Scalar>::K_D},
    {"K_M0", "kg", nullptr, &Hydrodynamics<Scalar>::K_M0},
    {"K_M", "kg/rad", nullptr, &Hydrodynamics<Scalar>::K_M},
    {"K_q1", "kg m^2/s", nullptr, &Hydrodynamics<Scalar>::K_q1},
    {"K_q2", "kg m^2", nullptr, &Hydrodynamics<Scalar>::K_q2},
};

// A field added to GliderParameters or Hydrodynamics must be added to the table too.
static_assert(sizeof(GliderParameters<double>) == kGliderParameterCount * sizeof(double),
              "every GliderParameters field has a row in kGliderParameterFields");

/// Index of the field called `name` in kGliderParameterFields, or kGliderParameterCount if none.
constexpr std::size_t glider_parameter_index(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kGliderParameterCount; ++i)
    if (name == kGliderParameterFields<double>[i].name) return i;
  return kGliderParameterCount;
}

/// Whether `name` is a GliderParameters field (e.g. the field of a validation Error).
constexpr bool is_glider_parameter(std::string_view name) noexcept {
  return glider_parameter_index(name) < kGliderParameterCount;
}

}  // namespace aug

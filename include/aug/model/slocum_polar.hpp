// SPDX-License-Identifier: MIT
#pragma once
// The lift/drag polar in the Slocum literature's non-dimensional form (Merckelbach et al. 2019,
// after Graver 2005) and its conversion to Graver's dimensional K coefficients (docs/model.md,
// "Two forms of the polar"):
//     L = 1/2 rho S (a_w + a_h) alpha U^2,   D = 1/2 rho S (C_d0 + C_d1 alpha^2) U^2
//     K_L = 1/2 rho S (a_w + a_h),  K_D0 = 1/2 rho S C_d0,  K_D = 1/2 rho S C_d1,  K_L0 = 0.
// The K form is the model's (aug/model/glider.hpp); this header only converts.

#include <cmath>

#include "aug/model/parameters.hpp"

namespace aug {

template <class Scalar>
struct SlocumPolar {
  Scalar S = Scalar(0.1);        ///< reference (wing) area [m^2]
  Scalar C_d0 = Scalar(0.16);    ///< parasite drag coefficient [-]
  Scalar C_d1 = Scalar(10.5);    ///< induced drag coefficient [1/rad^2]
  Scalar a_w = Scalar(3.73427);  ///< wing lift slope [1/rad] (wing_lift_slope(7, 43 deg))
  Scalar a_h = Scalar(3.8);      ///< hull lift slope [1/rad]

  /// Whitcomb's swept-wing lift slope for aspect ratio AR and sweep Omega [rad].
  static Scalar wing_lift_slope(Scalar AR, Scalar Omega) noexcept {
    const Scalar pi = Scalar(3.14159265358979323846);
    const Scalar t = std::tan(Omega);
    return Scalar(2) * pi * AR / (Scalar(2) + std::sqrt(AR * AR * (Scalar(1) + t * t) + Scalar(4)));
  }
  /// Induced drag of the wing (Oswald efficiency e) plus the hull's: a_w^2 / (pi e AR) + C_d1_hull.
  static Scalar induced_drag(Scalar a_w, Scalar AR, Scalar e, Scalar C_d1_hull) noexcept {
    const Scalar pi = Scalar(3.14159265358979323846);
    return a_w * a_w / (pi * e * AR) + C_d1_hull;
  }

  /// Graver's coefficients at density rho [kg/m^3]; `base` supplies the pitch-moment terms.
  Hydrodynamics<Scalar> to_hydrodynamics(Scalar rho,
                                         Hydrodynamics<Scalar> base = {}) const noexcept {
    const Scalar q = Scalar(0.5) * rho * S;
    base.K_L0 = Scalar(0);
    base.K_L = q * (a_w + a_h);
    base.K_D0 = q * C_d0;
    base.K_D = q * C_d1;
    return base;
  }
  /// The non-dimensional form of h at density rho and area S (the lift split wholly into a_w).
  static SlocumPolar from_hydrodynamics(const Hydrodynamics<Scalar>& h, Scalar rho,
                                        Scalar S) noexcept {
    const Scalar q = Scalar(0.5) * rho * S;
    SlocumPolar p;
    p.S = S;
    p.C_d0 = h.K_D0 / q;
    p.C_d1 = h.K_D / q;
    p.a_w = h.K_L / q;
    p.a_h = Scalar(0);
    return p;
  }
};

}  // namespace aug

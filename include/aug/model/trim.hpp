// SPDX-License-Identifier: MIT
#pragma once
// Steady glide (trim) for a desired glide-path angle xi_d and speed V_d (docs/model.md, "Trim").

#include <cmath>

#include "aug/model/parameters.hpp"
#include "aug/model/state.hpp"

namespace aug {

/// A steady glide: omega2 = r_p1_dot = w1 = u_b = 0 and every derivative of the model is zero.
template <class Scalar>
struct Trim {
  Scalar theta;  ///< pitch [rad]
  Scalar alpha;  ///< angle of attack [rad]
  Scalar xi;     ///< glide-path angle, < 0 dives [rad]
  Scalar m_em;   ///< net buoyancy, heavy positive [kg]
  Scalar m_b;    ///< ballast mass [kg]
  Scalar r_p1;   ///< moving-mass position [m]
  Scalar v1;     ///< body-x velocity [m/s]
  Scalar v3;     ///< body-z velocity [m/s]
  Scalar V;      ///< speed [m/s]

  /// The trim as a full state, at glide-path position (x0, z0).
  GliderState<Scalar> state(Scalar x0 = Scalar(0), Scalar z0 = Scalar(0)) const noexcept {
    GliderState<Scalar> s = GliderState<Scalar>::Zero();
    s[state::theta] = theta;
    s[state::v1] = v1;
    s[state::v3] = v3;
    s[state::r_p1] = r_p1;
    s[state::m_b] = m_b;
    s[state::x] = x0;
    s[state::z] = z0;
    return s;
  }
};

/// The shallowest glide angle [rad] with the sign of `sign_of` that the polar allows:
/// the quadratic in alpha has a real root only when q(cot xi) <= 1 (see compute_trim).
/// Returns 0 when no bound exists (K_D K_D0 = 0).
template <class Scalar>
Scalar shallowest_glide_angle(const Hydrodynamics<Scalar>& h, Scalar sign_of) noexcept {
  // q(c) = 4 K_D / K_L^2 c (K_D0 c + K_L0) <= 1  <=>  4 K_D K_D0 c^2 + 4 K_D K_L0 c - K_L^2 <= 0.
  const Scalar A = Scalar(4) * h.K_D * h.K_D0, B = Scalar(4) * h.K_D * h.K_L0, C = -h.K_L * h.K_L;
  if (!(A > Scalar(0))) return Scalar(0);
  const Scalar root = std::sqrt(B * B - Scalar(4) * A * C);
  const Scalar c =
      sign_of < Scalar(0) ? (-B - root) / (Scalar(2) * A) : (-B + root) / (Scalar(2) * A);
  return std::atan(Scalar(1) / c);
}

/// The model's valid speed range for a trim: 0 < V_d <= kTrimSpeedMax [m/s]. The quasi-steady
/// polar (K_L, K_D, K_M fitted near 0.3 m/s) is meaningless far beyond a few m/s, and a speed
/// near the overflow of V_d^2 would give an infinite or NaN trim.
inline constexpr double kTrimSpeedMax = 5.0;

/// Steady glide for (xi_d, V_d). Refuses a non-finite input, V_d outside 0 < V_d <=
/// kTrimSpeedMax (Error::limit = kTrimSpeedMax), |xi_d| >= 90 deg, a glide shallower than the
/// polar allows (Error::limit = the shallowest feasible angle [rad]), a trim that needs negative
/// ballast mass, and a trim that is not finite (never returned: every field of a trim is finite).
template <class Scalar>
Result<Trim<Scalar>> compute_trim(const GliderParameters<Scalar>& p, Scalar xi_d,
                                  Scalar V_d) noexcept {
  using detail::is_finite;
  const Status valid = p.validate();
  if (!valid.ok()) return valid.error();
  const Scalar half_pi = Scalar(1.57079632679489661923);
  if (!is_finite(xi_d)) return Error{"xi_d", "glide angle must be finite", double(xi_d)};
  if (!is_finite(V_d) || !(V_d > Scalar(0)))
    return Error{"V_d", "speed must be finite and > 0", double(V_d)};
  if (!(V_d <= Scalar(kTrimSpeedMax)))
    return Error{"V_d", "speed outside the model's valid range 0 < V <= 5 m/s", double(V_d), true,
                 kTrimSpeedMax};
  if (!(std::abs(xi_d) < half_pi))
    return Error{"xi_d", "glide angle must lie strictly between -90 and 90 deg", double(xi_d)};

  const auto& h = p.hydro;
  // Shallowest feasible angle for this direction (a level glide, xi_d = 0, is never feasible).
  const Scalar xi_min = shallowest_glide_angle(h, xi_d < Scalar(0) ? Scalar(-1) : Scalar(1));
  Error too_shallow{"xi_d",
                    "glide angle too shallow: no real angle of attack balances lift and drag",
                    double(xi_d), true, double(xi_min)};
  if (xi_d == Scalar(0)) return too_shallow;

  const Scalar cot = Scalar(1) / std::tan(xi_d);
  const Scalar q = Scalar(4) * (h.K_D / (h.K_L * h.K_L)) * cot * (h.K_D0 * cot + h.K_L0);
  if (!(q <= Scalar(1))) return too_shallow;
  // Small-|alpha| root of tan(xi) = -D/L, written as -q / (1 + sqrt(1 - q)) to avoid the
  // cancellation of the printed form (-1 + sqrt(1 - q)) near xi = 90 deg.
  const Scalar alpha_d =
      -(Scalar(2) / h.K_L) * (h.K_D0 * cot + h.K_L0) / (Scalar(1) + std::sqrt(Scalar(1) - q));

  const Scalar V2 = V_d * V_d;
  Trim<Scalar> t;
  t.alpha = alpha_d;
  t.xi = xi_d;
  t.V = V_d;
  t.m_em = (-std::sin(xi_d) * (h.K_D0 + h.K_D * alpha_d * alpha_d) +
            std::cos(xi_d) * (h.K_L0 + h.K_L * alpha_d)) *
           V2 / p.g;
  t.theta = xi_d + alpha_d;
  if (!(std::abs(t.theta) < half_pi))
    return Error{"xi_d", "trim pitch would reach +-90 deg", double(xi_d)};
  t.v1 = V_d * std::cos(alpha_d);
  t.v3 = V_d * std::sin(alpha_d);
  t.m_b = t.m_em + p.m_df - p.m_h - p.m_p;
  if (!is_finite(t.m_em) || !is_finite(t.m_b))
    return Error{"xi_d", "trim not finite (net buoyancy overflows: check the parameters)",
                 double(xi_d)};
  if (!(t.m_b >= Scalar(0)))
    return Error{"V_d", "trim needs a negative ballast mass m_b (glide too fast for the hull)",
                 double(V_d)};
  t.r_p1 = -p.r_p3 * std::tan(t.theta) +
           ((p.m_f3 - p.m_f1) * t.v1 * t.v3 + (h.K_M0 + h.K_M * alpha_d) * V2) /
               (p.m_p * p.g * std::cos(t.theta));
  if (p.r_b != Scalar(0)) t.r_p1 -= t.m_b * p.r_b / p.m_p;  // the ballast's moment, balanced
  for (const Scalar v : {t.theta, t.alpha, t.v1, t.v3, t.r_p1})
    if (!is_finite(v)) return Error{"xi_d", "trim not finite (check the parameters)", double(xi_d)};
  return t;
}

}  // namespace aug

// SPDX-License-Identifier: MIT
#pragma once
// Classic super-twisting algorithm, STW (Levant 1993; paper Eqs. 41-42 with p = 1/2):
//   v = -k1 |s|^(1/2) sign(s) + z,   z_dot = -k2 sign(s),   for  s_dot = v + d(t), |d_dot| <= L.

#include <array>
#include <cmath>
#include <string_view>

#include "aug/control/gain_field.hpp"
#include "aug/control/output_limits.hpp"
#include "aug/control/super_twisting_state.hpp"
#include "aug/core/result.hpp"

namespace aug::control {

template <class Scalar_>
struct SuperTwistingParams {
  using Scalar = Scalar_;
  static constexpr std::string_view name = "stw";  ///< in scenario files, --help and traces
  Scalar k1{};                                     ///< gain on |s|^(1/2) sign(s)
  Scalar k2{};                                     ///< gain on sign(s) in z_dot
  OutputLimits<Scalar> limits{};
  Discretisation discretisation = Discretisation::explicit_euler;

  Status validate() const noexcept {
    Status st = detail::check_positive("k1", k1);
    if (st) st = detail::check_positive("k2", k2);
    if (st) st = limits.validate();
    return st;
  }

  static constexpr std::array<GainField<SuperTwistingParams>, 2> gain_fields() noexcept {
    return {{{"k1", [](SuperTwistingParams& p) -> Scalar& { return p.k1; },
              GainRule::required_positive},
             {"k2", [](SuperTwistingParams& p) -> Scalar& { return p.k2; },
              GainRule::required_positive}}};
  }

  /// The generalised form with k3 = 0: phi2 = sign/2 there, so the gain on phi2 is 2 k2.
  detail::GeneralizedGains<Scalar> gains() const noexcept {
    return {k1, Scalar(2) * k2, Scalar(0)};
  }

  /// Levant's (2003) choice for |d_dot| <= L: k1 = 1.5 sqrt(L), k2 = 1.1 L.
  static Result<SuperTwistingParams> from_lipschitz_bound(Scalar L) noexcept {
    const Status st = detail::check_positive("L", L);
    if (!st) return st.error();
    SuperTwistingParams p;
    p.k1 = Scalar(1.5) * std::sqrt(L);
    p.k2 = Scalar(1.1) * L;
    return p;
  }
};

template <class Scalar>
using SuperTwisting = detail::ConstantGainSuperTwisting<SuperTwistingParams<Scalar>>;

}  // namespace aug::control

// SPDX-License-Identifier: MIT
#pragma once
// Generalised super-twisting algorithm with constant gains (Moreno & Osorio 2008), which is the
// paper's "VGSTW" as printed (Eqs. 47-48, Table 3 with k1 = gamma_i1, k2 = gamma_i2,
// k3 = gamma_i3):
//   v = -k1 phi1(s) + z,   z_dot = -k2 phi2(s),
//   phi1 = |s|^(1/2) sign(s) + k3 s,   phi2 = (1/2) sign(s) + (3/2) k3 |s|^(1/2) sign(s) + k3^2 s.

#include <array>
#include <string_view>

#include "aug/control/output_limits.hpp"
#include "aug/control/super_twisting.hpp"
#include "aug/control/super_twisting_state.hpp"
#include "aug/core/result.hpp"

namespace aug::control {

template <class Scalar_>
struct GeneralizedSuperTwistingParams {
  using Scalar = Scalar_;
  static constexpr std::string_view name = "generalized";  ///< as SuperTwistingParams::name
  Scalar k1{};                                             ///< gain on phi1 (gamma_i1)
  Scalar k2{};                                             ///< gain on phi2 (gamma_i2)
  Scalar k3{};  ///< linear term in phi1 (gamma_i3); 0 gives the classic STW with k2/2
  OutputLimits<Scalar> limits{};
  Discretisation discretisation = Discretisation::explicit_euler;

  Status validate() const noexcept {
    Status st = detail::check_positive("k1", k1);
    if (st) st = detail::check_positive("k2", k2);
    if (st) st = detail::check_non_negative("k3", k3);
    if (st) st = limits.validate();
    return st;
  }

  static constexpr std::array<GainField<GeneralizedSuperTwistingParams>, 3> gain_fields() noexcept {
    using P = GeneralizedSuperTwistingParams;
    return {{{"k1", [](P& p) -> Scalar& { return p.k1; }, GainRule::required_positive},
             {"k2", [](P& p) -> Scalar& { return p.k2; }, GainRule::required_positive},
             {"k3", [](P& p) -> Scalar& { return p.k3; }, GainRule::non_negative}}};
  }

  detail::GeneralizedGains<Scalar> gains() const noexcept { return {k1, k2, k3}; }

  /// The classic STW with the linear terms removed: k1, k2/2 (phi2 carries sign(s)/2).
  /// This is the fair STW baseline for a VGSTW gain set (docs/control.md).
  SuperTwistingParams<Scalar> classic_equivalent() const noexcept {
    SuperTwistingParams<Scalar> p;
    p.k1 = k1;
    p.k2 = Scalar(0.5) * k2;
    p.limits = limits;
    p.discretisation = discretisation;
    return p;
  }
};

template <class Scalar>
using GeneralizedSuperTwisting =
    detail::ConstantGainSuperTwisting<GeneralizedSuperTwistingParams<Scalar>>;

}  // namespace aug::control

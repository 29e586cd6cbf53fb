#pragma once
// Classic super-twisting algorithm, STW (Levant 1993; paper Eqs. 41-42 with p = 1/2):
//   v = -k1 |s|^(1/2) sign(s) + z,   z_dot = -k2 sign(s),   for  s_dot = v + d(t), |d_dot| <= L.

#include <cmath>

#include "aug/control/output_limits.hpp"
#include "aug/control/super_twisting_state.hpp"
#include "aug/core/result.hpp"

namespace aug::control {

template <class Scalar>
struct SuperTwistingParams {
  Scalar k1{};  ///< gain on |s|^(1/2) sign(s)
  Scalar k2{};  ///< gain on sign(s) in z_dot
  OutputLimits<Scalar> limits{};
  Discretisation discretisation = Discretisation::explicit_euler;

  Status validate() const noexcept {
    Status st = detail::check_positive("k1", k1);
    if (st) st = detail::check_positive("k2", k2);
    if (st) st = limits.validate();
    return st;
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
class SuperTwisting : public detail::SuperTwistingState<Scalar> {
 public:
  using Params = SuperTwistingParams<Scalar>;

  /// Zero gains, output always zero; build a working controller with create().
  SuperTwisting() = default;

  /// Refuses invalid parameters with an Error naming the field ("k1", "k2", "v_max", ...).
  static Result<SuperTwisting> create(const Params& params) noexcept {
    const Status st = params.validate();
    if (!st) return st.error();
    return SuperTwisting(params);
  }

  const Params& params() const noexcept { return params_; }

  /// {v, dz/dt} at (s, z), for a simulator that integrates z with the plant.
  Derivative<Scalar> continuous(Scalar s, Scalar z) const noexcept {
    return this->evaluate_continuous(s, z, gains());
  }

  /// One sample of the sampled controller: returns v_k and advances the internal z by dt.
  Scalar update(Scalar s, Scalar dt) noexcept { return this->step(s, dt, gains()); }

  /// Sets z so that the next (explicit) output equals v: a bumpless start from another law.
  Status set_z_bumpless(Scalar s, Scalar v) noexcept { return this->bumpless(s, v, gains()); }

 private:
  explicit SuperTwisting(const Params& params) noexcept
      : detail::SuperTwistingState<Scalar>(params.limits, params.discretisation), params_(params) {}

  // Generalised form with k3 = 0: phi2 = sign/2, so the gain on phi2 is 2 k2.
  detail::GeneralizedGains<Scalar> gains() const noexcept {
    return {params_.k1, Scalar(2) * params_.k2, Scalar(0)};
  }

  Params params_{};
};

}  // namespace aug::control

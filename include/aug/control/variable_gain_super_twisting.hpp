// SPDX-License-Identifier: MIT
#pragma once
// Variable-gain super-twisting algorithm (Davila, Moreno & Fridman, ACC 2010) for
//   s_dot = -k1(t,x) phi1(s) + x2 + rho1,   x2_dot = -k2(t,x) phi2(s) + rho2,
// with x2 = z + d and the perturbations bounded by the user-supplied functions
//   |rho1| <= g1(t,x) |phi1(s)|,   |rho2| <= g2(t,x) |phi2(s)|
// (a plain matched d with |d_dot| <= L gives rho1 = 0, rho2 = d_dot, g1 = 0, g2 = 2L). With the
// design constants beta, epsilon, delta > 0 the gains
//   k1 = delta + (1/beta) [ (2 epsilon g1 + g2)^2 / (4 epsilon) + 2 epsilon g2 + epsilon
//                           + (2 epsilon + g1)(beta + 4 epsilon^2) ]
//   k2 = beta + 4 epsilon^2 + 2 epsilon k1
// make V = zeta' P zeta, zeta = [phi1, x2], P = [[beta + 4 epsilon^2, -2 epsilon],
// [-2 epsilon, 1]], a strict Lyapunov function. The gains are evaluated at every sample and z
// integrates k2(t,x) phi2(s) (not k2 times the integral of phi2).

#include <array>
#include <string_view>

#include "aug/control/gain_field.hpp"
#include "aug/control/output_limits.hpp"
#include "aug/control/super_twisting_state.hpp"
#include "aug/core/result.hpp"

namespace aug::control {

/// Current values of the perturbation bounds g1(t,x), g2(t,x) (both >= 0).
template <class Scalar>
struct PerturbationBounds {
  Scalar g1{};
  Scalar g2{};

  Status validate() const noexcept {
    Status st = detail::check_non_negative("g1", g1);
    if (st) st = detail::check_non_negative("g2", g2);
    return st;
  }
};

template <class Scalar>
struct VariableGains {
  Scalar k1{};
  Scalar k2{};
};

template <class Scalar_>
struct VariableGainSuperTwistingParams {
  using Scalar = Scalar_;
  static constexpr std::string_view name = "variable_gain";  ///< as SuperTwistingParams::name
  Scalar beta{};                                             ///< > 0
  Scalar epsilon{};                                          ///< > 0
  Scalar delta{};                                            ///< > 0, margin on k1
  Scalar k3{};                                               ///< >= 0, linear term of phi1, phi2
  /// Used by the update(s, dt) / continuous(s, z) overloads: constant bounds.
  PerturbationBounds<Scalar> bounds{};
  OutputLimits<Scalar> limits{};
  Discretisation discretisation = Discretisation::explicit_euler;

  Status validate() const noexcept {
    Status st = detail::check_positive("beta", beta);
    if (st) st = detail::check_positive("epsilon", epsilon);
    if (st) st = detail::check_positive("delta", delta);
    if (st) st = detail::check_non_negative("k3", k3);
    if (st) st = bounds.validate();
    if (st) st = limits.validate();
    return st;
  }

  static constexpr std::array<GainField<VariableGainSuperTwistingParams>, 6>
  gain_fields() noexcept {
    using P = VariableGainSuperTwistingParams;
    return {{{"beta", [](P& p) -> Scalar& { return p.beta; }, GainRule::required_positive},
             {"epsilon", [](P& p) -> Scalar& { return p.epsilon; }, GainRule::required_positive},
             {"delta", [](P& p) -> Scalar& { return p.delta; }, GainRule::required_positive},
             {"k3", [](P& p) -> Scalar& { return p.k3; }, GainRule::number},
             {"g1", [](P& p) -> Scalar& { return p.bounds.g1; }, GainRule::number, false},
             {"g2", [](P& p) -> Scalar& { return p.bounds.g2; }, GainRule::number, false}}};
  }

  /// k1(t,x), k2(t,x) for the current bounds (formulas above). Bounds are not checked here.
  VariableGains<Scalar> gains(const PerturbationBounds<Scalar>& b) const noexcept {
    const Scalar e = epsilon;
    const Scalar p11 = beta + Scalar(4) * e * e;  // P(1,1)
    const Scalar a = Scalar(2) * e * b.g1 + b.g2;
    VariableGains<Scalar> k;
    k.k1 =
        delta +
        (a * a / (Scalar(4) * e) + Scalar(2) * e * b.g2 + e + (Scalar(2) * e + b.g1) * p11) / beta;
    k.k2 = p11 + Scalar(2) * e * k.k1;
    return k;
  }
};

template <class Scalar>
class VariableGainSuperTwisting : public detail::SuperTwistingState<Scalar> {
 public:
  using Params = VariableGainSuperTwistingParams<Scalar>;
  using Bounds = PerturbationBounds<Scalar>;

  /// Output always zero; build a working controller with create().
  VariableGainSuperTwisting() = default;

  /// Refuses invalid parameters with an Error naming the field ("beta", "epsilon", "g2", ...).
  static Result<VariableGainSuperTwisting> create(const Params& params) noexcept {
    return aug::detail::create_by_init<VariableGainSuperTwisting>(params);
  }

  /// In-place form of create() (MCU start-up: no Result chain on the stack): validates params,
  /// then rebuilds this algorithm from them, reset. On an error it is left unchanged.
  [[nodiscard]] Status init(const Params& params) noexcept {
    const Status st = params.validate();
    if (st) *this = VariableGainSuperTwisting(params);
    return st;
  }

  const Params& params() const noexcept { return params_; }

  /// {v, dz/dt} at (s, z) with the current bounds; invalid bounds give {valid = false}.
  [[nodiscard]] Derivative<Scalar> continuous(Scalar s, Scalar z,
                                              const Bounds& bounds) const noexcept {
    if (!bounds.validate()) {
      Derivative<Scalar> d;
      d.valid = false;
      return d;
    }
    return this->evaluate_continuous(s, z, generalized(params_.gains(bounds)));
  }
  [[nodiscard]] Derivative<Scalar> continuous(Scalar s, Scalar z) const noexcept {
    return continuous(s, z, params_.bounds);
  }

  /// One sample with the current bounds g1(t_k, x_k), g2(t_k, x_k): returns v_k, advances z.
  /// Invalid bounds are refused like a non-finite s (state kept, output held, fault raised).
  Scalar update(Scalar s, Scalar dt, const Bounds& bounds) noexcept {
    if (!bounds.validate()) return this->hold(Fault::invalid_bounds);
    gains_ = params_.gains(bounds);
    return this->step(s, dt, generalized(gains_));
  }
  /// With params().bounds: validated by init(), their gains computed there.
  Scalar update(Scalar s, Scalar dt) noexcept {
    gains_ = constant_gains_;
    return this->step(s, dt, generalized(gains_));
  }

  /// Gains for the bounds of the last update with valid bounds (params().bounds before any).
  const VariableGains<Scalar>& gains() const noexcept { return gains_; }

  /// Sets z so that the next (explicit) output with the given bounds equals v.
  Status set_z_bumpless(Scalar s, Scalar v, const Bounds& bounds) noexcept {
    const Status st = bounds.validate();
    if (!st) return st;
    return this->bumpless(s, v, generalized(params_.gains(bounds)));
  }

 private:
  explicit VariableGainSuperTwisting(const Params& params) noexcept
      : detail::SuperTwistingState<Scalar>(params.limits, params.discretisation),
        params_(params),
        constant_gains_(params.gains(params.bounds)),
        gains_(constant_gains_) {}

  detail::GeneralizedGains<Scalar> generalized(const VariableGains<Scalar>& k) const noexcept {
    return {k.k1, k.k2, params_.k3};
  }

  Params params_{};
  VariableGains<Scalar> constant_gains_{};  ///< of params_.bounds
  VariableGains<Scalar> gains_{};
};

}  // namespace aug::control

// SPDX-License-Identifier: MIT
#pragma once
// What the three super-twisting controllers share: the integral state z, the last output, the
// fault flag, the output limits, and the two discretisations. Written once, in the generalised
// form (docs/control.md, "The algorithms"):
//   v = -k1 phi1(s) + z,   z_dot = -k2 phi2(s),   s_dot = v + perturbation.
// The classic STW is k3 = 0 with the sign gain doubled, because phi2(s) = sign(s)/2 there.

#include <cmath>

#include "aug/control/output_limits.hpp"
#include "aug/control/sign_functions.hpp"
#include "aug/core/result.hpp"

namespace aug::control {

/// How update(s, dt) advances z (docs/control.md, "Discretisation and simulation").
enum class Discretisation {
  /// v_k = -k1 phi1(s_k) + z_k, z_{k+1} = z_k - h k2 phi2(s_k). Sampled accuracy |s| = O(h^2),
  /// but chattering grows with the gains and h.
  explicit_euler,
  /// Brogliato, Polyakov & Efimov (IEEE TAC 2020): phi1, phi2 at the predicted s_{k+1} of the
  /// unperturbed loop, solved in closed form. No gain-induced chattering.
  implicit,
};

/// Why the last update(s) were refused. The state is unchanged and the output held.
enum class Fault {
  none,
  non_finite_s,
  invalid_dt,         ///< dt not finite or dt <= 0
  invalid_bounds,     ///< variable-gain perturbation bounds negative or not finite
  non_finite_result,  ///< the step would have produced a non-finite z or v (overflow)
};

/// The continuous form: what a simulator needs to integrate z together with the plant.
template <class Scalar>
struct Derivative {
  Scalar v{};      ///< output, after the output limits
  Scalar z_dot{};  ///< dz/dt; zero in the saturating direction and at |z| = z_max
  Saturation saturation = Saturation::none;
  bool valid = true;  ///< false for a non-finite s or z (then v = z_dot = 0)
};

namespace detail {

/// Gains of the generalised form for one evaluation.
template <class Scalar>
struct GeneralizedGains {
  Scalar k1;
  Scalar k2;
  Scalar k3;
};

template <class Scalar>
Status check_positive(const char* field, Scalar value) noexcept {
  if (aug::detail::is_finite(value) && value > Scalar(0)) return Ok{};
  return Error{field, "must be positive and finite", static_cast<double>(value)};
}

template <class Scalar>
Status check_non_negative(const char* field, Scalar value) noexcept {
  if (aug::detail::is_finite(value) && value >= Scalar(0)) return Ok{};
  return Error{field, "must be non-negative and finite", static_cast<double>(value)};
}

/// One implicit step (Brogliato, Polyakov & Efimov 2020) of the unperturbed loop
///   s+ = s + h v,  v = -k1 phi1(s+) + z+,  z+ = z - h k2 phi2(s+),  sign(0) in [-1, 1].
/// Returns p = -k1 phi1(s+) and z+; then v = p + z+.
template <class Scalar>
struct ImplicitStep {
  Scalar p;
  Scalar z_next;
};

template <class Scalar>
ImplicitStep<Scalar> implicit_step(Scalar s, Scalar z, Scalar h,
                                   const GeneralizedGains<Scalar>& g) noexcept {
  // Eliminating v and z+ leaves  s+ + h k1 phi1(s+) + h^2 k2 phi2(s+) = q.
  const Scalar q = s + h * z;
  const Scalar abs_q = std::abs(q);
  const Scalar dead_zone = Scalar(0.5) * h * h * g.k2;  // h^2 k2 |phi2(0)|
  if (abs_q <= dead_zone) {
    // s+ = 0 is reachable within one step: v = z+ = -s/h.
    return {Scalar(0), -s / h};
  }
  // Otherwise s+ = r^2 sign(q) with r > 0 the positive root of a r^2 + b r + c = 0.
  const Scalar a = Scalar(1) + h * g.k1 * g.k3 + h * h * g.k2 * g.k3 * g.k3;
  const Scalar b = h * g.k1 + Scalar(1.5) * h * h * g.k2 * g.k3;
  const Scalar c = dead_zone - abs_q;  // < 0
  // r = (-b + sqrt(b^2 - 4ac)) / (2a), written without the cancellation for small |c|.
  const Scalar r = Scalar(-2) * c / (b + std::sqrt(b * b - Scalar(4) * a * c));
  const Scalar sg = sign(q);
  const Scalar phi1_next = sg * (r + g.k3 * r * r);
  const Scalar phi2_next = sg * (Scalar(0.5) + Scalar(1.5) * g.k3 * r + g.k3 * g.k3 * r * r);
  return {-g.k1 * phi1_next, z - h * g.k2 * phi2_next};
}

/// Base of the controllers: state, accessors, and the shared evaluation. Not used on its own.
template <class Scalar>
class SuperTwistingState {
 public:
  /// The integral z (the estimate of minus the matched perturbation at steady state).
  Scalar z() const noexcept { return z_; }
  /// Sets z (bumpless start); clamped to |z| <= z_max. Refuses a non-finite value.
  Status set_z(Scalar z) noexcept {
    if (!aug::detail::is_finite(z)) return Error{"z", "must be finite", static_cast<double>(z)};
    z_ = limits_.clamp_z(z);
    return Ok{};
  }
  /// z = 0, output 0, no saturation, fault cleared.
  void reset() noexcept {
    z_ = Scalar(0);
    output_ = Scalar(0);
    saturation_ = Saturation::none;
    fault_ = Fault::none;
  }

  /// The last valid output (zero before the first valid update).
  Scalar output() const noexcept { return output_; }
  Saturation saturation() const noexcept { return saturation_; }

  /// Raised by a refused update; stays raised until clear_fault() or reset().
  bool fault() const noexcept { return fault_ != Fault::none; }
  /// Reason of the most recent refused update since the last clear.
  Fault fault_reason() const noexcept { return fault_; }
  void clear_fault() noexcept { fault_ = Fault::none; }

  const OutputLimits<Scalar>& limits() const noexcept { return limits_; }
  /// Cheap, may be called every sample (e.g. to shift the limits by an equivalent control).
  /// z is clamped to the new z_max. Invalid limits are refused and the old ones kept.
  Status set_output_limits(const OutputLimits<Scalar>& limits) noexcept {
    const Status st = limits.validate();
    if (!st) return st;
    limits_ = limits;
    z_ = limits_.clamp_z(z_);
    return Ok{};
  }

  Discretisation discretisation() const noexcept { return discretisation_; }

 protected:
  SuperTwistingState() = default;
  SuperTwistingState(const OutputLimits<Scalar>& limits, Discretisation discretisation) noexcept
      : limits_(limits), discretisation_(discretisation) {}

  Derivative<Scalar> evaluate_continuous(Scalar s, Scalar z,
                                         const GeneralizedGains<Scalar>& g) const noexcept {
    Derivative<Scalar> d;
    if (!aug::detail::is_finite(s) || !aug::detail::is_finite(z)) {
      d.valid = false;
      return d;
    }
    const Scalar v = -g.k1 * phi1(s, g.k3) + z;
    const Scalar z_dot = -g.k2 * phi2(s, g.k3);
    d.saturation = limits_.classify(v);
    const bool at_z_bound =
        (z >= limits_.z_max && z_dot > Scalar(0)) || (z <= -limits_.z_max && z_dot < Scalar(0));
    d.z_dot = (OutputLimits<Scalar>::blocks(d.saturation, z_dot) || at_z_bound) ? Scalar(0) : z_dot;
    d.v = limits_.clamp_output(v);
    return d;
  }

  Scalar step(Scalar s, Scalar dt, const GeneralizedGains<Scalar>& g) noexcept {
    if (!aug::detail::is_finite(s)) return hold(Fault::non_finite_s);
    if (!aug::detail::is_finite(dt) || !(dt > Scalar(0))) return hold(Fault::invalid_dt);

    const bool is_implicit = discretisation_ == Discretisation::implicit;
    Scalar p;       // -k1 phi1 at the point the scheme evaluates it
    Scalar z_next;  // candidate z_{k+1}
    if (is_implicit) {
      const ImplicitStep<Scalar> st = implicit_step(s, z_, dt, g);
      p = st.p;
      z_next = st.z_next;
    } else {
      p = -g.k1 * phi1(s, g.k3);
      z_next = z_ - dt * g.k2 * phi2(s, g.k3);
    }
    // The explicit scheme outputs with z_k, the implicit one with its solution z_{k+1} (the
    // output it asks for, clamped to the limits below, even when conditional integration then
    // keeps z: in the dead zone p = 0 and the whole step, -s/h, is in z_{k+1}; the blocked z
    // would leave v = z_k, e.g. 0, and s would stay where it is under a saturated output).
    const Scalar v = p + (is_implicit ? limits_.clamp_z(z_next) : z_);
    const Saturation sat = limits_.classify(v);
    if (OutputLimits<Scalar>::blocks(sat, z_next - z_)) z_next = z_;  // conditional integration
    z_next = limits_.clamp_z(z_next);
    const Scalar out = limits_.clamp_output(v);
    if (!aug::detail::is_finite(z_next) || !aug::detail::is_finite(out)) {
      return hold(Fault::non_finite_result);
    }
    z_ = z_next;
    output_ = out;
    saturation_ = limits_.classify(v);
    return out;
  }

  /// z such that the explicit output -k1 phi1(s) + z equals v.
  Status bumpless(Scalar s, Scalar v, const GeneralizedGains<Scalar>& g) noexcept {
    if (!aug::detail::is_finite(s)) return Error{"s", "must be finite", static_cast<double>(s)};
    return set_z(v + g.k1 * phi1(s, g.k3));
  }

  Scalar hold(Fault why) noexcept {
    fault_ = why;
    return output_;
  }

 private:
  Scalar z_{0};
  Scalar output_{0};
  Saturation saturation_ = Saturation::none;
  Fault fault_ = Fault::none;
  OutputLimits<Scalar> limits_{};
  Discretisation discretisation_ = Discretisation::explicit_euler;
};

/// A super-twisting algorithm whose gains are fixed by its parameters (STW and the generalised
/// form): `Params::gains()` maps them onto the generalised form the shared state evaluates.
template <class P>
class ConstantGainSuperTwisting : public SuperTwistingState<typename P::Scalar> {
 public:
  using Params = P;
  using Scalar = typename P::Scalar;

  /// Zero gains, output always zero; build a working controller with create().
  ConstantGainSuperTwisting() = default;

  /// Refuses invalid parameters with an Error naming the field ("k1", "k2", "v_max", ...).
  static Result<ConstantGainSuperTwisting> create(const Params& params) noexcept {
    return aug::detail::create_by_init<ConstantGainSuperTwisting>(params);
  }

  /// In-place form of create() (MCU start-up: no Result chain on the stack): validates params,
  /// then rebuilds this algorithm from them, reset. On an error it is left unchanged.
  [[nodiscard]] Status init(const Params& params) noexcept {
    const Status st = params.validate();
    if (st) *this = ConstantGainSuperTwisting(params);
    return st;
  }

  const Params& params() const noexcept { return params_; }

  /// {v, dz/dt} at (s, z), for a simulator that integrates z with the plant.
  [[nodiscard]] Derivative<Scalar> continuous(Scalar s, Scalar z) const noexcept {
    return this->evaluate_continuous(s, z, params_.gains());
  }

  /// One sample of the sampled controller: returns v_k and advances the internal z by dt.
  Scalar update(Scalar s, Scalar dt) noexcept { return this->step(s, dt, params_.gains()); }

  /// Sets z so that the next (explicit) output equals v: a bumpless start from another law.
  Status set_z_bumpless(Scalar s, Scalar v) noexcept {
    return this->bumpless(s, v, params_.gains());
  }

 private:
  explicit ConstantGainSuperTwisting(const Params& params) noexcept
      : SuperTwistingState<Scalar>(params.limits, params.discretisation), params_(params) {}

  Params params_{};
};

}  // namespace detail
}  // namespace aug::control

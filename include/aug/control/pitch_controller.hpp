// SPDX-License-Identifier: MIT
#pragma once
// The paper's pitch channel (Eqs. 35, 39, 41-44 with the sign corrected; docs/control.md):
//   s1 = c1 e1 + e1_dot,  e1 = theta - theta_d,
//   w1 = u1_eq + u1_dis,  u1_eq = (f1 + c1 e1_dot - theta_d_ddot) / g1   (nominal model),
//   s1_dot = -g1 u1_dis + perturbation, so u1_dis = -v (unnormalised) or -v / g1 (normalised),
// where v is the super-twisting output for s1 (v = -k1 phi1(s1) + z, z_dot = -k2 phi2(s1)).

#include <limits>

#include "aug/control/references.hpp"
#include "aug/control/sliding_channel.hpp"
#include "aug/model/glider.hpp"

namespace aug::control {

/// How the super-twisting output enters w1.
enum class InputGain {
  /// u1_dis = -v: gains in units of w1 (the paper's Table 3; ~8-10 s pitch settling).
  unnormalised,
  /// u1_dis = -v / g1: gains act directly on s1_dot (~30x more aggressive with Table 3).
  normalised,
};

template <class Scalar>
struct PitchControllerParams {
  Scalar c1{};  ///< sliding-surface slope [1/s]
  AlgorithmParams<Scalar> algorithm{};
  InputGain input_gain = InputGain::unnormalised;
  /// The paper subtracts the disturbance itself in u1_eq (it assumes delta1 is known). Off by
  /// default: a real controller leaves the disturbance to the super-twisting term.
  bool known_disturbance = false;
  Scalar w1_max = std::numeric_limits<Scalar>::infinity();  ///< |w1| limit [m/s^2]
  GliderParameters<Scalar> nominal{};  ///< the controller's own model copy (never the plant's)

  Status validate() const noexcept {
    if (!aug::detail::is_finite(c1) || !(c1 > Scalar(0)))
      return Error{"c1", "must be positive and finite", static_cast<double>(c1)};
    if (!(w1_max > Scalar(0)))
      return Error{"w1_max", "must be > 0 (infinity for no limit)", static_cast<double>(w1_max)};
    Status st = nominal.validate();
    if (st) st = algorithm.validate();
    // g1 has the sign of r_p3; r_p3 = 0 leaves the pitch without a direct input (g1 = 0).
    if (st && !(nominal.r_p3 > Scalar(0)))
      return Error{"r_p3", "must be > 0 (mass below the centre of buoyancy; g1 = 0 at r_p3 = 0)",
                   static_cast<double>(nominal.r_p3)};
    return st;
  }
};

/// What one evaluation of the pitch law produces.
template <class Scalar>
struct PitchOutput {
  Scalar w1{};     ///< moving-mass acceleration command, after the limit [m/s^2]
  Scalar s1{};     ///< sliding variable [rad/s]
  Scalar u1_eq{};  ///< equivalent control [m/s^2]
  Scalar z_dot{};  ///< dz/dt of the super-twisting integral (continuous form)
  bool valid = true;
};

template <class Scalar>
class PitchController {
 public:
  using Params = PitchControllerParams<Scalar>;
  using State = GliderState<Scalar>;

  PitchController() = default;

  static Result<PitchController> create(const Params& p) noexcept {
    return aug::detail::create_by_init<PitchController>(p);
  }

  /// In-place initialisation (MCU start-up, docs/embedding.md): validates p, then rebuilds this
  /// loop from it, reset. On an error this loop is left unchanged.
  [[nodiscard]] Status init(const Params& p) noexcept {
    const Status st = p.validate();
    if (!st) return st;
    params_ = p;
    model_ = GliderModel<Scalar>(p.nominal);
    const Status built = channel_.init(p.algorithm);  // validated with p: cannot fail here
    reset();
    return built;
  }

  const Params& params() const noexcept { return params_; }
  /// The super-twisting algorithm and its integral z (readable, settable, resettable).
  SuperTwistingAlgorithm<Scalar>& algorithm() noexcept { return channel_.algorithm(); }
  const SuperTwistingAlgorithm<Scalar>& algorithm() const noexcept { return channel_.algorithm(); }
  Scalar z() const noexcept { return channel_.z(); }

  /// Continuous form at integral value z: w1 and dz/dt, for a simulator integrating z.
  /// `delta1` is used only with known_disturbance.
  [[nodiscard]] PitchOutput<Scalar> continuous(const State& x, const PitchReference<Scalar>& ref,
                                               Scalar z, Scalar delta1 = Scalar(0)) const noexcept {
    PitchOutput<Scalar> out;
    Scalar g1{};
    if (!prepare(x, ref, delta1, out, g1)) return out;
    const Derivative<Scalar> d = channel_.evaluate(out.s1, z, shifted_limits(out.u1_eq, g1));
    out.valid = d.valid;
    out.z_dot = d.z_dot;
    out.w1 = to_w1(d.v, out.u1_eq, g1);
    return out;
  }

  /// Sampled form: w1 for this sample, advancing z by dt. A non-finite state or reference holds
  /// the last w1 and raises fault(); the internal state is unchanged.
  [[nodiscard]] Scalar update(const State& x, const PitchReference<Scalar>& ref, Scalar dt,
                              Scalar delta1 = Scalar(0)) noexcept {
    PitchOutput<Scalar> out;
    Scalar g1{};
    Scalar v{};
    if (!prepare(x, ref, delta1, out, g1)) {
      channel_.refuse();
      held_ = true;
      return last_.w1;
    }
    held_ = true;
    if (!channel_.step(out.s1, dt, shifted_limits(out.u1_eq, g1), v)) return last_.w1;
    out.w1 = to_w1(v, out.u1_eq, g1);
    last_ = out;
    held_ = false;
    return out.w1;
  }

  /// The last accepted sample (w1, s1, u1_eq).
  const PitchOutput<Scalar>& last() const noexcept { return last_; }
  /// The last update() was refused and returned the held command (last().w1).
  bool held() const noexcept { return held_; }
  /// Latched by a refused update(); sticky until clear_fault() or reset().
  bool fault() const noexcept { return channel_.fault(); }
  void clear_fault() noexcept { channel_.clear_fault(); }
  void reset() noexcept {
    channel_.reset();
    last_ = {};
    held_ = false;
  }

  /// s1 = c1 e1 + e1_dot.
  Scalar sliding_variable(const State& x, const PitchReference<Scalar>& ref) const noexcept {
    return params_.c1 * (x[state::theta] - ref.theta_d) + (x[state::omega2] - ref.theta_d_dot);
  }

 private:
  bool prepare(const State& x, const PitchReference<Scalar>& ref, Scalar delta1,
               PitchOutput<Scalar>& out, Scalar& g1) const noexcept {
    using aug::detail::is_finite;
    for (int i = 0; i < state::dynamic_size; ++i)
      if (!is_finite(x[i])) return out.valid = false;
    if (!is_finite(ref.theta_d) || !is_finite(ref.theta_d_dot) || !is_finite(ref.theta_d_ddot) ||
        !is_finite(delta1))
      return out.valid = false;
    const PitchSplit<Scalar> split = model_.pitch_split(x);
    g1 = split.g1;
    const Scalar e1_dot = x[state::omega2] - ref.theta_d_dot;
    out.s1 = sliding_variable(x, ref);
    out.u1_eq = (split.f1 + params_.c1 * e1_dot - ref.theta_d_ddot) / g1;
    if (params_.known_disturbance) out.u1_eq -= delta1;
    return true;
  }

  // w1 = u1_eq - v (unnormalised) or u1_eq - v / g1 (normalised).
  Scalar to_w1(Scalar v, Scalar u1_eq, Scalar g1) const noexcept {
    return params_.input_gain == InputGain::normalised ? u1_eq - v / g1 : u1_eq - v;
  }

  // |w1| <= w1_max expressed as limits on v (w1 decreases with v).
  OutputLimits<Scalar> shifted_limits(Scalar u1_eq, Scalar g1) const noexcept {
    OutputLimits<Scalar> l = channel_.limits();  // keeps the configured z_max
    const Scalar k = params_.input_gain == InputGain::normalised ? g1 : Scalar(1);  // > 0
    l.v_min = k * (u1_eq - params_.w1_max);
    l.v_max = k * (u1_eq + params_.w1_max);
    return l;
  }

  Params params_{};
  GliderModel<Scalar> model_{};
  detail::SlidingChannel<Scalar> channel_{};
  PitchOutput<Scalar> last_{};
  bool held_ = false;
};

}  // namespace aug::control

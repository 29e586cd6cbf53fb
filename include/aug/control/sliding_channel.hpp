// SPDX-License-Identifier: MIT
#pragma once
// One sliding-mode channel: a super-twisting algorithm whose output limits are recomputed every
// sample (an actuator limit on u_eq + v is a limit on v that moves with u_eq), with a sticky
// fault flag. Shared by the pitch and buoyancy controllers.

#include "aug/control/super_twisting_algorithm.hpp"

namespace aug::control::detail {

template <class Scalar>
class SlidingChannel {
 public:
  SlidingChannel() = default;
  explicit SlidingChannel(const SuperTwistingAlgorithm<Scalar>& a) noexcept : algorithm_(a) {}

  /// In place (MCU start-up): the algorithm of p built in this channel, fault cleared; on an
  /// error the channel is left unchanged.
  [[nodiscard]] Status init(const AlgorithmParams<Scalar>& p) noexcept {
    const Status st = algorithm_.init(p);
    if (st) fault_ = false;
    return st;
  }

  /// Continuous form at integral z within `limits` (the object is not changed). Invalid limits
  /// (NaN, v_min > v_max) give {valid = false}.
  /// `bounds`: this sample's perturbation bounds for the variable-gain algorithm (nullptr: its
  /// constant params.bounds; the other algorithms ignore them).
  [[nodiscard]] Derivative<Scalar> evaluate(
      Scalar s, Scalar z, const OutputLimits<Scalar>& limits,
      const PerturbationBounds<Scalar>* bounds = nullptr) const noexcept {
    SuperTwistingAlgorithm<Scalar> alg = algorithm_;
    if (!alg.state().set_output_limits(limits)) {  // e.g. NaN from a non-finite u_eq
      Derivative<Scalar> d;
      d.valid = false;
      return d;
    }
    return bounds ? alg.continuous(s, z, *bounds) : alg.continuous(s, z);
  }

  /// Sampled step within `limits`. False when the sample was refused (z unchanged, v the held
  /// output, fault raised): by the algorithm, or because `limits` are invalid (NaN, e.g. from a
  /// non-finite equivalent control). Detected even when an earlier refusal left the flag raised.
  /// `bounds` as in evaluate().
  [[nodiscard]] bool step(Scalar s, Scalar dt, const OutputLimits<Scalar>& limits, Scalar& v,
                          const PerturbationBounds<Scalar>* bounds = nullptr) noexcept {
    auto& st = algorithm_.state();
    if (st.fault()) fault_ = true;  // keep an earlier refusal visible
    st.clear_fault();
    if (!st.set_output_limits(limits)) {
      fault_ = true;
      v = st.output();
      return false;
    }
    v = bounds ? algorithm_.update(s, dt, *bounds) : algorithm_.update(s, dt);
    if (st.fault()) fault_ = true;
    return !st.fault();
  }

  /// Marks a refused sample (e.g. a non-finite measurement seen by the controller).
  void refuse() noexcept { fault_ = true; }

  SuperTwistingAlgorithm<Scalar>& algorithm() noexcept { return algorithm_; }
  const SuperTwistingAlgorithm<Scalar>& algorithm() const noexcept { return algorithm_; }
  Scalar z() const noexcept { return algorithm_.state().z(); }
  /// Limits as configured (z_max); v_min/v_max are overwritten every sample.
  OutputLimits<Scalar> limits() const noexcept { return algorithm_.state().limits(); }
  bool fault() const noexcept { return fault_ || algorithm_.state().fault(); }
  void clear_fault() noexcept {
    fault_ = false;
    algorithm_.state().clear_fault();
  }
  void reset() noexcept {
    algorithm_.state().reset();
    fault_ = false;
  }

 private:
  SuperTwistingAlgorithm<Scalar> algorithm_{};
  bool fault_ = false;
};

}  // namespace aug::control::detail

#pragma once
// Run-time choice of one of the three super-twisting algorithms (STW, generalised, variable
// gain), for controllers whose algorithm is picked by configuration. No heap, no virtuals: the
// three small objects sit side by side and a switch forwards to the chosen one.

#include "aug/control/generalized_super_twisting.hpp"
#include "aug/control/super_twisting.hpp"
#include "aug/control/variable_gain_super_twisting.hpp"

namespace aug::control {

enum class Algorithm {
  stw,            ///< classic super-twisting (Levant 1993)
  generalized,    ///< phi1/phi2 with constant gains: the paper's "VGSTW" (Table 3)
  variable_gain,  ///< Davila, Moreno & Fridman (2010): k1(t,x), k2(t,x) from perturbation bounds
};

template <class Scalar>
struct AlgorithmParams {
  Algorithm kind = Algorithm::stw;
  SuperTwistingParams<Scalar> stw{};                        ///< used when kind == stw
  GeneralizedSuperTwistingParams<Scalar> generalized{};     ///< used when kind == generalized
  VariableGainSuperTwistingParams<Scalar> variable_gain{};  ///< kind == variable_gain

  Status validate() const noexcept {
    switch (kind) {
      case Algorithm::stw:
        return stw.validate();
      case Algorithm::generalized:
        return generalized.validate();
      case Algorithm::variable_gain:
        return variable_gain.validate();
    }
    return Error{"algorithm", "unknown kind", static_cast<double>(kind)};
  }
};

template <class Scalar>
class SuperTwistingAlgorithm {
 public:
  using Params = AlgorithmParams<Scalar>;

  SuperTwistingAlgorithm() = default;

  static Result<SuperTwistingAlgorithm> create(const Params& p) noexcept {
    const Status st = p.validate();
    if (!st) return st.error();
    SuperTwistingAlgorithm a;
    a.kind_ = p.kind;
    switch (p.kind) {
      case Algorithm::stw:
        a.stw_ = SuperTwisting<Scalar>::create(p.stw).value();
        break;
      case Algorithm::generalized:
        a.generalized_ = GeneralizedSuperTwisting<Scalar>::create(p.generalized).value();
        break;
      case Algorithm::variable_gain:
        a.variable_gain_ = VariableGainSuperTwisting<Scalar>::create(p.variable_gain).value();
        break;
    }
    return a;
  }

  Algorithm kind() const noexcept { return kind_; }

  Derivative<Scalar> continuous(Scalar s, Scalar z) const noexcept {
    switch (kind_) {
      case Algorithm::stw:
        return stw_.continuous(s, z);
      case Algorithm::generalized:
        return generalized_.continuous(s, z);
      case Algorithm::variable_gain:
        return variable_gain_.continuous(s, z);
    }
    return {};
  }

  Scalar update(Scalar s, Scalar dt) noexcept {
    switch (kind_) {
      case Algorithm::stw:
        return stw_.update(s, dt);
      case Algorithm::generalized:
        return generalized_.update(s, dt);
      case Algorithm::variable_gain:
        return variable_gain_.update(s, dt);
    }
    return Scalar(0);
  }

  /// The shared state (z, output, fault, limits) of the active algorithm.
  const detail::SuperTwistingState<Scalar>& state() const noexcept { return active(); }
  detail::SuperTwistingState<Scalar>& state() noexcept {
    return const_cast<detail::SuperTwistingState<Scalar>&>(
        static_cast<const SuperTwistingAlgorithm&>(*this).active());
  }

 private:
  const detail::SuperTwistingState<Scalar>& active() const noexcept {
    switch (kind_) {
      case Algorithm::generalized:
        return generalized_;
      case Algorithm::variable_gain:
        return variable_gain_;
      case Algorithm::stw:
        break;
    }
    return stw_;
  }

  Algorithm kind_ = Algorithm::stw;
  SuperTwisting<Scalar> stw_{};
  GeneralizedSuperTwisting<Scalar> generalized_{};
  VariableGainSuperTwisting<Scalar> variable_gain_{};
};

}  // namespace aug::control

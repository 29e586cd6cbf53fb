// SPDX-License-Identifier: MIT
#pragma once
// The paper's control structure: one sliding loop per channel, the pitch loop commanding the
// moving-mass acceleration w1 directly (PitchController) and the buoyancy loop the ballast rate
// (BuoyancyController). Both channels in one object: what an autopilot calls every sample.

#include <Eigen/Core>

#include "aug/control/buoyancy_controller.hpp"
#include "aug/control/control_sample.hpp"
#include "aug/control/pitch_controller.hpp"

namespace aug::control {

template <class Scalar>
struct SingleLoopParams {
  PitchControllerParams<Scalar> pitch{};
  BuoyancyControllerParams<Scalar> buoyancy{};

  Status validate() const noexcept {
    const Status st = pitch.validate();
    return st ? buoyancy.validate() : st;
  }
};

template <class Scalar>
class SingleLoopController {
 public:
  using Params = SingleLoopParams<Scalar>;
  using State = GliderState<Scalar>;
  static constexpr int integral_count = 2;
  using Integrals = Eigen::Matrix<Scalar, integral_count, 1>;  ///< [z1, z2]

  SingleLoopController() = default;

  static Result<SingleLoopController> create(const Params& p) noexcept {
    return aug::detail::create_by_init<SingleLoopController>(p);
  }

  /// In-place initialisation into existing storage (MCU start-up, docs/embedding.md): builds
  /// both loops from p into this controller. On an error this controller is left unchanged.
  [[nodiscard]] Status init(const Params& p) noexcept {
    // Both checked before either loop changes (the pitch loop's error first, as create() did).
    Status st = p.pitch.validate();
    if (st) st = p.buoyancy.validate();
    if (!st) return st;
    st = pitch_.init(p.pitch);
    if (st) st = buoyancy_.init(p.buoyancy);
    return st;
  }

  /// Sampled form: the commands for this sample; advances both integrals by dt.
  [[nodiscard]] ControlSample<Scalar> update(const State& x, const GliderReference<Scalar>& ref,
                                             Scalar dt,
                                             const KnownDisturbance<Scalar>& d = {}) noexcept {
    ControlSample<Scalar> out;
    out.z1 = pitch_.z();  // the integrals this sample's output uses (z_k, before the update)
    out.z2 = buoyancy_.z();
    out.u[input::w1] = pitch_.update(x, ref.pitch, dt, d.delta1);
    out.u[input::u_b] = buoyancy_.update(x[state::m_b], ref.buoyancy, dt, d.delta2);
    out.s1 = pitch_.last().s1;
    out.s2 = buoyancy_.last().s2;
    out.held = pitch_.held() || buoyancy_.held();
    out.fault = fault();
    return out;
  }

  /// Continuous form at integrals z: the commands, and dz/dt into z_dot.
  [[nodiscard]] ControlSample<Scalar> continuous(
      const State& x, const GliderReference<Scalar>& ref, const Integrals& z, Integrals& z_dot,
      const KnownDisturbance<Scalar>& d = {}) const noexcept {
    const PitchOutput<Scalar> p = pitch_.continuous(x, ref.pitch, z[0], d.delta1);
    const BuoyancyOutput<Scalar> b =
        buoyancy_.continuous(x[state::m_b], ref.buoyancy, z[1], d.delta2);
    ControlSample<Scalar> out;
    out.u << p.w1, b.u_b;
    out.s1 = p.s1;
    out.s2 = b.s2;
    out.z1 = z[0];
    out.z2 = z[1];
    out.held = !(p.valid && b.valid);
    out.fault = fault();
    z_dot << p.z_dot, b.z_dot;
    return out;
  }

  Integrals integrals() const noexcept { return Integrals(pitch_.z(), buoyancy_.z()); }
  /// Integrals for the continuous form starting at x: the current z1, z2.
  Integrals initial_integrals(const State& /*x*/) const noexcept { return integrals(); }
  /// Sets [z1, z2] (each clamped to its z_max). A non-finite value is refused and neither set.
  [[nodiscard]] Status set_integrals(const Integrals& z) noexcept {
    for (int i = 0; i < integral_count; ++i)
      if (!aug::detail::is_finite(z[i])) return Error{"z", "must be finite", double(z[i])};
    const Status st = pitch_.algorithm().state().set_z(z[0]);
    return st ? buoyancy_.algorithm().state().set_z(z[1]) : st;
  }

  bool fault() const noexcept { return pitch_.fault() || buoyancy_.fault(); }
  /// Clears the fault flags; the integrals are kept.
  void clear_fault() noexcept {
    pitch_.clear_fault();
    buoyancy_.clear_fault();
  }
  void reset() noexcept {
    pitch_.reset();
    buoyancy_.reset();
  }
  PitchController<Scalar>& pitch() noexcept { return pitch_; }
  BuoyancyController<Scalar>& buoyancy() noexcept { return buoyancy_; }

 private:
  PitchController<Scalar> pitch_{};
  BuoyancyController<Scalar> buoyancy_{};
};

}  // namespace aug::control

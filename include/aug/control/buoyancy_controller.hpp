// SPDX-License-Identifier: MIT
#pragma once
// The paper's net-buoyancy channel (Eqs. 36, 40): s2 = m_b - m_b_d (= m_em - m_em_d),
// u_b = m_b_d_dot + v, with v the super-twisting output for s2 (input gain +1); or, at the
// autopilot's cycle, the pump driven to the set volume (pump_volume_law.hpp).

#include <limits>

#include "aug/control/pump_volume_law.hpp"
#include "aug/control/references.hpp"
#include "aug/control/sliding_channel.hpp"

namespace aug::control {

/// What sets the ballast rate at each (outer) sample.
enum class BuoyancyLaw {
  super_twisting,  ///< the paper's sliding loop on s2 (a rate command)
  volume,          ///< the pump on/off toward m_b_d with a hysteresis (sampled form only)
};

template <class Scalar>
struct BuoyancyControllerParams {
  BuoyancyLaw law = BuoyancyLaw::super_twisting;
  AlgorithmParams<Scalar> algorithm{};  ///< law = super_twisting
  /// law = volume: the pump starts when the measured |m_b - m_b_d| exceeds this [kg].
  Scalar hysteresis = Scalar(0.001);
  /// The paper's known-disturbance term (-delta2 in u2_eq); off by default.
  bool known_disturbance = false;
  Scalar u_b_max = std::numeric_limits<Scalar>::infinity();  ///< |u_b| limit [kg/s]
  /// Ballast tank capacity [kg]: no pumping beyond it (u_b <= 0 at m_b_max, >= 0 at m_b_min).
  Scalar m_b_min = -std::numeric_limits<Scalar>::infinity();
  Scalar m_b_max = std::numeric_limits<Scalar>::infinity();

  // Out of line: keeps its temporaries off init()'s frame (MCU start-up stack).
  [[gnu::noinline]] Status validate() const noexcept {
    if (!(u_b_max > Scalar(0)))
      return Error{"u_b_max", "must be > 0 (infinity for no limit)", static_cast<double>(u_b_max)};
    if (!(m_b_min < m_b_max))
      return Error{"m_b_max", "ballast capacity must exceed m_b_min", static_cast<double>(m_b_max),
                   true, static_cast<double>(m_b_min)};
    if (!aug::detail::is_finite(hysteresis) || !(hysteresis >= Scalar(0)))
      return Error{"hysteresis", "must be >= 0 and finite [kg]", static_cast<double>(hysteresis)};
    return law == BuoyancyLaw::volume ? Status(Ok{}) : algorithm.validate();
  }
};

template <class Scalar>
struct BuoyancyOutput {
  Scalar u_b{};    ///< ballast-rate command, after the limit [kg/s]
  Scalar s2{};     ///< sliding variable [kg]
  Scalar z_dot{};  ///< dz/dt (continuous form)
  /// |u_eq + z| / u_b_max of the sliding loop (sampled form; 0 with no limit or the volume law)
  Scalar margin{};
  bool valid = true;
};

template <class Scalar>
class BuoyancyController {
 public:
  using Params = BuoyancyControllerParams<Scalar>;

  BuoyancyController() = default;

  static Result<BuoyancyController> create(const Params& p) noexcept {
    return aug::detail::create_by_init<BuoyancyController>(p);
  }

  /// In-place initialisation (MCU start-up, docs/embedding.md): validates p, then rebuilds this
  /// loop from it, reset. On an error this loop is left unchanged.
  [[nodiscard]] Status init(const Params& p) noexcept {
    const Status st = p.validate();
    if (!st) return st;
    params_ = p;
    reset();
    if (p.law == BuoyancyLaw::volume) return st;  // no algorithm
    return channel_.init(p.algorithm);            // validated with p: cannot fail here
  }

  const Params& params() const noexcept { return params_; }
  SuperTwistingAlgorithm<Scalar>& algorithm() noexcept { return channel_.algorithm(); }
  const SuperTwistingAlgorithm<Scalar>& algorithm() const noexcept { return channel_.algorithm(); }
  Scalar z() const noexcept { return channel_.z(); }

  [[nodiscard]] BuoyancyOutput<Scalar> continuous(
      Scalar m_b, const BuoyancyReference<Scalar>& ref, Scalar z, Scalar delta2 = Scalar(0),
      const PerturbationBounds<Scalar>* bounds = nullptr) const noexcept {
    BuoyancyOutput<Scalar> out;
    Scalar u_eq{};
    if (!prepare(m_b, ref, delta2, out, u_eq)) return out;
    if (params_.law == BuoyancyLaw::volume) {  // a sampled law: no continuous form
      out.valid = false;
      return out;
    }
    const Derivative<Scalar> d = channel_.evaluate(out.s2, z, shifted_limits(m_b, u_eq), bounds);
    out.valid = d.valid;
    out.z_dot = d.z_dot;
    out.u_b = u_eq + d.v;
    return out;
  }

  /// Sampled form; a non-finite input holds the last u_b and raises fault(). `bounds`: this
  /// sample's perturbation bounds for the variable-gain algorithm (nullptr: its constant ones).
  [[nodiscard]] Scalar update(Scalar m_b, const BuoyancyReference<Scalar>& ref, Scalar dt,
                              Scalar delta2 = Scalar(0),
                              const PerturbationBounds<Scalar>* bounds = nullptr) noexcept {
    BuoyancyOutput<Scalar> out;
    Scalar u_eq{};
    Scalar v{};
    const bool volume = params_.law == BuoyancyLaw::volume;
    if (!prepare(m_b, ref, delta2, out, u_eq) ||
        (volume && !(aug::detail::is_finite(dt) && dt > Scalar(0)))) {
      channel_.refuse();
      held_ = true;
      return last_.u_b;
    }
    if (volume) {
      out.u_b = pump_.update(m_b, out.s2, dt, params_.hysteresis, params_.u_b_max, params_.m_b_min,
                             params_.m_b_max);
      last_ = out;
      held_ = false;
      return out.u_b;
    }
    held_ = true;
    if (!channel_.step(out.s2, dt, shifted_limits(m_b, u_eq), v, bounds)) return last_.u_b;
    out.u_b = u_eq + v;
    const Scalar used = u_eq + channel_.z();
    out.margin = params_.u_b_max < std::numeric_limits<Scalar>::infinity()
                     ? (used < Scalar(0) ? -used : used) / params_.u_b_max
                     : Scalar(0);
    last_ = out;
    held_ = false;
    return out.u_b;
  }

  const BuoyancyOutput<Scalar>& last() const noexcept { return last_; }
  /// The last update() was refused and returned the held command (last().u_b).
  bool held() const noexcept { return held_; }
  /// Latched by a refused update(); sticky until clear_fault() or reset().
  bool fault() const noexcept { return channel_.fault(); }
  void clear_fault() noexcept { channel_.clear_fault(); }
  void reset() noexcept {
    channel_.reset();
    pump_.reset();
    last_ = {};
    held_ = false;
  }

 private:
  bool prepare(Scalar m_b, const BuoyancyReference<Scalar>& ref, Scalar delta2,
               BuoyancyOutput<Scalar>& out, Scalar& u_eq) const noexcept {
    using aug::detail::is_finite;
    if (!is_finite(m_b) || !is_finite(ref.m_b_d) || !is_finite(ref.m_b_d_dot) || !is_finite(delta2))
      return out.valid = false;
    out.s2 = m_b - ref.m_b_d;
    u_eq = ref.m_b_d_dot - (params_.known_disturbance ? delta2 : Scalar(0));
    return true;
  }

  // |u_b| <= u_b_max and the tank capacity, expressed as limits on v = u_b - u_eq.
  OutputLimits<Scalar> shifted_limits(Scalar m_b, Scalar u_eq) const noexcept {
    OutputLimits<Scalar> l = channel_.limits();
    const Scalar lo = m_b <= params_.m_b_min ? Scalar(0) : -params_.u_b_max;
    const Scalar hi = m_b >= params_.m_b_max ? Scalar(0) : params_.u_b_max;
    l.v_min = lo - u_eq;
    l.v_max = hi - u_eq;
    return l;
  }

  Params params_{};
  detail::SlidingChannel<Scalar> channel_{};
  PumpVolumeLaw<Scalar> pump_{};
  BuoyancyOutput<Scalar> last_{};
  bool held_ = false;
};

}  // namespace aug::control

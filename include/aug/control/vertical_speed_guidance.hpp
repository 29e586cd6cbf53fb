// SPDX-License-Identifier: MIT
#pragma once
// Vertical-speed guidance (docs/cascade.md, "Guidance"): the outer loop a glider pilot flies. It
// holds the depth rate z_dot (down positive) at its command by moving the buoyancy loop's ballast
// reference m_b_d, on top of the trim's: a PI law on the low-passed depth-rate error,
//     m_b_d = m_b_trim + k_p e + k_i int e dt,   e = z_dot_command - z_dot_filtered,
// bounded to m_b_trim +- delta_max and to the tank, the integral frozen while bounded. Heavier
// dives faster and climbs slower, so the same sign serves dives (command > 0) and climbs
// (command < 0). The pitch reference is not touched: at a held pitch the glide angle stays and the
// speed follows the net buoyancy (V^2 ~ m_em), so the depth rate does too.
// GuidedController wraps any two-channel controller (update(y, ref, dt, known)). Header-only,
// float or double, no heap.

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

#include "aug/control/references.hpp"
#include "aug/core/result.hpp"
#include "aug/model/state.hpp"

namespace aug::control {

template <class Scalar>
struct VerticalSpeedGuidanceParams {
  Scalar z_dot_command = Scalar(0.1);  ///< [m/s], down positive (a dive); < 0 climbs
  Scalar k_p = Scalar(1.0);            ///< [kg per m/s]
  Scalar k_i = Scalar(0.05);           ///< [kg per m] (kg/s per m/s of error)
  Scalar tau = Scalar(5);              ///< low-pass time constant of the measured depth rate [s]
  Scalar delta_max = Scalar(0.3);      ///< most ballast added to (or taken from) the trim's [kg]
  Scalar m_b_min = Scalar(0);          ///< ballast tank [kg]
  Scalar m_b_max = Scalar(2);

  [[nodiscard]] Status validate() const noexcept {
    using std::isfinite;
    if (!isfinite(z_dot_command) || z_dot_command == Scalar(0))
      return Error{"vertical_speed", "must be finite and not 0", double(z_dot_command)};
    if (!isfinite(k_p) || k_p < Scalar(0)) return Error{"k_p", "must be >= 0", double(k_p)};
    if (!isfinite(k_i) || k_i < Scalar(0)) return Error{"k_i", "must be >= 0", double(k_i)};
    if (!(k_p > Scalar(0) || k_i > Scalar(0)))
      return Error{"k_p", "k_p or k_i must be > 0", double(k_p)};
    if (!isfinite(tau) || tau < Scalar(0)) return Error{"tau", "must be >= 0", double(tau)};
    if (!isfinite(delta_max) || !(delta_max > Scalar(0)))
      return Error{"delta_max", "must be > 0", double(delta_max)};
    if (!isfinite(m_b_min) || !isfinite(m_b_max) || !(m_b_min < m_b_max))
      return Error{"m_b_max", "must exceed m_b_min", double(m_b_max)};
    return Ok{};
  }
};

template <class Scalar>
class VerticalSpeedGuidance {
 public:
  using Params = VerticalSpeedGuidanceParams<Scalar>;

  explicit VerticalSpeedGuidance(const Params& p = Params{}) noexcept : p_(p) {}

  /// The depth rate of a state, over ground, down positive: -v1 sin(theta) + v3 cos(theta).
  static Scalar depth_rate(const GliderState<Scalar>& x) noexcept {
    using std::cos;
    using std::sin;
    return -x[state::v1] * sin(x[state::theta]) + x[state::v3] * cos(x[state::theta]);
  }

  void reset() noexcept {
    integral_ = Scalar(0);
    started_ = false;
  }

  /// The ballast reference for this sample: the trim's `m_b_trim` plus the PI correction on the
  /// depth rate `z_dot` measured now; dt > 0 is the sample time. A non-finite input holds the
  /// last correction.
  Scalar update(Scalar m_b_trim, Scalar z_dot, Scalar dt) noexcept {
    using std::isfinite;
    if (!isfinite(z_dot) || !isfinite(m_b_trim) || !isfinite(dt) || !(dt > Scalar(0)))
      return bounded(m_b_trim + last_);
    if (!started_) {
      filtered_ = z_dot;
      started_ = true;
    } else {
      filtered_ += dt / (p_.tau + dt) * (z_dot - filtered_);
    }
    const Scalar e = p_.z_dot_command - filtered_;
    const Scalar integral = integral_ + p_.k_i * e * dt;
    const Scalar wanted = m_b_trim + p_.k_p * e + integral;
    const Scalar out = bounded(m_b_trim, wanted);
    // Anti-windup: the integral moves only while the output is within its bounds, or back in.
    if (out == wanted || (wanted > out) != (e > Scalar(0))) integral_ = integral;
    last_ = out - m_b_trim;
    return out;
  }

  /// Holds: the trim plus the integral, no proportional term, the integral frozen; the filter
  /// goes on following z_dot. A mission's inflection: the depth rate reverses by the buoyancy
  /// loop's step to the new trim, which the guidance must not read as an error to integrate.
  Scalar hold(Scalar m_b_trim, Scalar z_dot, Scalar dt) noexcept {
    using std::isfinite;
    if (isfinite(z_dot) && isfinite(dt) && dt > Scalar(0)) {
      if (!started_) {
        filtered_ = z_dot;
        started_ = true;
      } else {
        filtered_ += dt / (p_.tau + dt) * (z_dot - filtered_);
      }
    }
    if (!isfinite(m_b_trim)) return bounded(m_b_trim + last_);
    const Scalar out = bounded(m_b_trim, m_b_trim + integral_);
    last_ = out - m_b_trim;
    return out;
  }

  /// A new command (a mission's next leg). The integral is kept: it is the buoyancy the water
  /// has added or taken, the same ballast correction for a dive as for a climb.
  void set_command(Scalar z_dot_command) noexcept { p_.z_dot_command = z_dot_command; }

  Scalar command() const noexcept { return p_.z_dot_command; }
  Scalar filtered() const noexcept { return filtered_; }
  Scalar integral() const noexcept { return integral_; }
  const Params& params() const noexcept { return p_; }

 private:
  Scalar bounded(Scalar m_b) const noexcept { return std::clamp(m_b, p_.m_b_min, p_.m_b_max); }
  Scalar bounded(Scalar m_b_trim, Scalar m_b) const noexcept {
    const Scalar lo = std::max(p_.m_b_min, m_b_trim - p_.delta_max);
    const Scalar hi = std::min(p_.m_b_max, m_b_trim + p_.delta_max);
    return lo <= hi ? std::clamp(m_b, lo, hi) : bounded(m_b_trim);
  }

  Params p_;
  Scalar integral_ = Scalar(0);
  Scalar filtered_ = Scalar(0);
  Scalar last_ = Scalar(0);
  bool started_ = false;
};

/// A guided controller's sample: the wrapped controller's, plus the references it was given.
template <class Inner, class Scalar>
struct GuidedSample : Inner {
  Scalar m_b_d_used{};     ///< the ballast reference the guidance gave the buoyancy loop [kg]
  Scalar z_dot_command{};  ///< [m/s]
};

/// `Loop` (a two-channel controller) flown with vertical-speed guidance on its ballast reference.
template <class Loop, class Scalar = double>
class GuidedController {
 public:
  using State = GliderState<Scalar>;
  using InnerSample = decltype(std::declval<Loop&>().update(
      std::declval<const State&>(), std::declval<const GliderReference<Scalar>&>(), Scalar(0),
      std::declval<const KnownDisturbance<Scalar>&>()));
  using Sample = GuidedSample<InnerSample, Scalar>;

  GuidedController(const Loop& loop, const VerticalSpeedGuidanceParams<Scalar>& p) noexcept
      : loop_(loop), guidance_(p) {}

  /// The guidance sets ref's m_b_d from the depth rate of `y` (what the sensors give), then the
  /// wrapped controller flies the reference.
  [[nodiscard]] Sample update(const State& y, const GliderReference<Scalar>& ref, Scalar dt,
                              const KnownDisturbance<Scalar>& d = {}) noexcept {
    GliderReference<Scalar> r = ref;
    const Scalar z_dot = VerticalSpeedGuidance<Scalar>::depth_rate(y);
    r.buoyancy.m_b_d = hold_ ? guidance_.hold(ref.buoyancy.m_b_d, z_dot, dt)
                             : guidance_.update(ref.buoyancy.m_b_d, z_dot, dt);
    r.buoyancy.m_b_d_dot = Scalar(0);
    Sample out;
    static_cast<InnerSample&>(out) = loop_.update(y, r, dt, d);
    out.m_b_d_used = r.buoyancy.m_b_d;
    out.z_dot_command = guidance_.command();
    return out;
  }

  /// A mission's leg: its depth-rate command, and whether the guidance holds (its inflection).
  void set_leg(Scalar z_dot_command, bool hold) noexcept {
    guidance_.set_command(z_dot_command);
    hold_ = hold;
  }

  const Loop& loop() const noexcept { return loop_; }
  const VerticalSpeedGuidance<Scalar>& guidance() const noexcept { return guidance_; }

 private:
  Loop loop_;
  VerticalSpeedGuidance<Scalar> guidance_;
  bool hold_ = false;
};

/// Whether a controller is already guided.
template <class T>
struct is_guided : std::false_type {};
template <class Loop, class Scalar>
struct is_guided<GuidedController<Loop, Scalar>> : std::true_type {};

}  // namespace aug::control

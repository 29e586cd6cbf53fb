// SPDX-License-Identifier: MIT
#pragma once
// The pitch law Slocum operators fly (docs/autopilot-rate.md), as smerckel/glidersim's
// `resolvePitch` models it: once per autopilot cycle the battery-position command is nudged in
// proportion to the error in tan(pitch),
//   c[k+1] = c[k] + k_p (tan(theta[k]) - tan(theta_d)),   |c| <= r_p1_max,
// (too nose-up: the mass goes forward; an integrating law, the command keeps what it learnt).
// The command sent to the drive r_c changes only when c has moved more than `deadband` from the
// last one sent: the drive's deadband (glidersim's LinearActuator deadbandWidth), applied here so
// an ideal drive sees the steps a Slocum's drive would make. glidersim's values, in its units
// (inches of battery travel): Kp = 0.4 in per unit of tan error (pitchPID), deadband 0.05 in
// (shallow hardware) / 0.02 in (deep), battery range +-1 in (shallow) / +-1.4 in (deep), cycle
// 4 s. The defaults below are the shallow ones in SI (1 in = 0.0254 m).

#include <cmath>

#include "aug/control/held_sample.hpp"
#include "aug/control/references.hpp"
#include "aug/core/result.hpp"
#include "aug/model/state.hpp"

namespace aug::control {

template <class Scalar>
struct PilotPitchParams {
  Scalar k_p = Scalar(0.4 * 0.0254);        ///< nudge per unit tan(pitch) error [m]
  Scalar deadband = Scalar(0.05 * 0.0254);  ///< command change the drive ignores [m]
  Scalar r_p1_max = Scalar(1.0 * 0.0254);   ///< rail |r_c| <= r_p1_max [m]
  /// Pitch beyond which tan() is not evaluated (the error saturates there) [rad].
  Scalar theta_max = Scalar(1.3);

  Status validate() const noexcept {
    using aug::detail::is_finite;
    if (!is_finite(k_p) || !(k_p > Scalar(0)))
      return Error{"k_p", "must be positive and finite [m]", static_cast<double>(k_p)};
    if (!is_finite(deadband) || deadband < Scalar(0))
      return Error{"deadband", "must be >= 0 and finite [m]", static_cast<double>(deadband)};
    if (!is_finite(r_p1_max) || !(r_p1_max > Scalar(0)))
      return Error{"r_p1_max", "rail must be positive and finite [m]",
                   static_cast<double>(r_p1_max)};
    if (!(deadband < r_p1_max))
      return Error{"deadband", "must be below the rail", static_cast<double>(deadband), true,
                   static_cast<double>(r_p1_max)};
    if (!is_finite(theta_max) || !(theta_max > Scalar(0)) || !(theta_max < Scalar(1.5707963)))
      return Error{"theta_max", "must lie in (0, pi/2) [rad]", static_cast<double>(theta_max)};
    return Ok{};
  }
};

template <class Scalar>
struct PilotSample {
  Scalar r_c{};          ///< command sent to the drive [m]
  Scalar command{};      ///< the accumulated command c [m]
  Scalar tan_error{};    ///< tan(theta) - tan(theta_d)
  bool sent = false;     ///< r_c changed at this cycle (c left the deadband)
  bool at_rail = false;  ///< c is at the rail
  bool held = false;     ///< refused (non-finite input): r_c is the previous one
  bool fault = false;    ///< a cycle was refused since create() or reset() (sticky)
};

template <class Scalar>
class PilotPitchController {
 public:
  using Params = PilotPitchParams<Scalar>;
  using State = GliderState<Scalar>;

  PilotPitchController() = default;

  static Result<PilotPitchController> create(const Params& p) noexcept {
    return aug::detail::create_by_init<PilotPitchController>(p);
  }
  [[nodiscard]] Status init(const Params& p) noexcept {
    const Status st = p.validate();
    if (!st) return st;
    p_ = p;
    reset();
    return Ok{};
  }

  /// One autopilot cycle. The first accepted cycle starts the command at the measured mass
  /// position (clamped to the rail). A non-finite theta, r_p1 or theta_d is refused: the last
  /// command is returned, nothing changes, the fault latches.
  [[nodiscard]] PilotSample<Scalar> update(const State& x,
                                           const PitchReference<Scalar>& ref) noexcept {
    using aug::detail::is_finite;
    if (!is_finite(x[state::theta]) || !is_finite(x[state::r_p1]) || !is_finite(ref.theta_d))
      return detail::held_sample(last_, fault_);
    if (!started_) {
      c_ = clamp(x[state::r_p1]);
      sent_ = c_;
      started_ = true;
    }
    PilotSample<Scalar> out;
    out.tan_error = std::tan(limit_pitch(x[state::theta])) - std::tan(limit_pitch(ref.theta_d));
    const Scalar c = c_ + p_.k_p * out.tan_error;
    c_ = clamp(c);
    out.at_rail = c_ != c;
    const Scalar gap = c_ - sent_;
    out.sent = (gap < Scalar(0) ? -gap : gap) > p_.deadband;
    if (out.sent) sent_ = c_;
    out.r_c = sent_;
    out.command = c_;
    out.fault = fault_;
    last_ = out;
    return out;
  }

  const PilotSample<Scalar>& last() const noexcept { return last_; }
  const Params& params() const noexcept { return p_; }
  bool fault() const noexcept { return fault_; }
  void clear_fault() noexcept { fault_ = false; }
  void reset() noexcept {
    c_ = sent_ = Scalar(0);
    started_ = false;
    last_ = {};
    fault_ = false;
  }

 private:
  Scalar clamp(Scalar r) const noexcept {
    return r > p_.r_p1_max ? p_.r_p1_max : (r < -p_.r_p1_max ? -p_.r_p1_max : r);
  }
  Scalar limit_pitch(Scalar t) const noexcept {
    return t > p_.theta_max ? p_.theta_max : (t < -p_.theta_max ? -p_.theta_max : t);
  }

  Params p_{};
  Scalar c_{}, sent_{};
  bool started_ = false;
  PilotSample<Scalar> last_{};
  bool fault_ = false;
};

}  // namespace aug::control

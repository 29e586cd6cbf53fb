// SPDX-License-Identifier: MIT
#pragma once
// What one evaluation of a two-channel structure (SingleLoopController, CascadeController)
// returns: the commands, what a trace shows, whether this sample was held and whether a fault
// is latched.

#include "aug/control/references.hpp"
#include "aug/model/state.hpp"

namespace aug::control {

template <class Scalar>
struct ControlSample {
  GliderInput<Scalar> u = GliderInput<Scalar>::Zero();  ///< [w1, u_b]
  Scalar s1{}, s2{};  ///< sliding variables of the pitch and buoyancy loops
  Scalar z1{}, z2{};  ///< super-twisting integrals of the pitch and buoyancy loops
  Scalar s_m{};       ///< the cascade's inner mass-position surface [m/s] (0 in the paper's law)
  /// The mass position the structure asks of the drive [m], a servo drive's setpoint
  /// (aug/world/actuators.hpp): the cascade's filtered reference r_ref, or with a sampled outer
  /// law (lqi, sliding, pilot) its command r_c; 0 in the paper's law (none).
  Scalar r_p1_ref{};
  /// An actuator (mass command at the rail, w1, pump rate or tank) has been at its limit longer
  /// than the structure's saturation_time: out of authority. Sticky until reset().
  bool saturated = false;
  /// The authority the cascade's inner and buoyancy sliding loops use, the larger of
  /// |u_eq + z| / limit (w1_max, u_b_max): z converges to minus the disturbance while the loop
  /// slides, so near 1 a slightly larger disturbance is out of reach. 0 without finite limits
  /// and in the paper's law.
  Scalar margin{};
  /// update(): this sample was refused (non-finite state, reference or dt, invalid limits, or a
  /// non-finite internal result), by at least one channel: the refused commands are the previous
  /// accepted ones (zero before the first) and the refused loops' integrals did not advance.
  /// continuous(): the evaluation was refused (non-finite input); u is then not meaningful.
  bool held = false;
  /// A fault is latched: a sample was refused since create(), clear_fault() or reset() (this one
  /// included). Sticky: a good sample after a fault reports held = false, fault = true.
  bool fault = false;
};

}  // namespace aug::control

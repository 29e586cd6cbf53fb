// SPDX-License-Identifier: MIT
#pragma once
// The cascade's parameters (cascade_controller.hpp, docs/cascade.md): the outer sliding loop
// (or the sampled outer law that replaces it), the command filter and the rail, the inner
// mass-position loop, the buoyancy loop, the saturation rule, the controller's model copy and the
// multi-rate decimation. validate() names the first field out of range.

#include <limits>

#include "aug/control/buoyancy_controller.hpp"
#include "aug/control/command_filter.hpp"
#include "aug/control/discrete_sliding_pitch_controller.hpp"
#include "aug/control/disturbance_bound_model.hpp"
#include "aug/control/pilot_pitch_controller.hpp"
#include "aug/control/pitch_controller.hpp"
#include "aug/model/parameters.hpp"

namespace aug::control {

/// What sets the mass-position command r_c at each outer sample.
enum class OuterLaw {
  super_twisting,  ///< the sliding loop on s1_bar = s1 - xi (the paper's algorithms)
  lqi,             ///< discrete LQ with integral action, designed for T (sliding.lqi)
  sliding,         ///< discrete super-twisting on the LQI's surface, designed for T
  pilot,           ///< the operators' tan-pitch nudge per cycle (PilotPitchParams)
};

template <class Scalar>
struct CascadeParams {
  Scalar c1{};                           ///< outer surface slope [1/s]
  AlgorithmParams<Scalar> outer{};       ///< on s1_bar = s1 - xi; output v in rad/s^2
  Scalar k_xi = Scalar(5);               ///< compensator pole [1/s] (docs/cascade.md)
  Scalar r_p1_max = Scalar(0.1);         ///< rail: |r_c| <= r_p1_max [m]
  CommandFilterParams<Scalar> filter{};  ///< rate_max is the mass speed bound [m/s]
  Scalar c_r{};                          ///< inner surface slope [1/s]
  AlgorithmParams<Scalar> inner{};       ///< on s_r; output in m/s^2
  Scalar w1_max = std::numeric_limits<Scalar>::infinity();  ///< |w1| [m/s^2]
  BuoyancyControllerParams<Scalar> buoyancy{};
  /// An actuator (the mass command at the rail, w1, the pump rate or the tank) at its limit for
  /// longer than this (net of a quarter of the time off the limit) raises
  /// ControlSample::saturated [s] (infinity: never).
  Scalar saturation_time = Scalar(5);
  GliderParameters<Scalar> nominal{};  ///< the controller's own model copy
  /// Updates per outer sample (>= 1): the outer pitch loop, the buoyancy loop and xi run at every
  /// N-th update() with step N dt and are held in between; the command filter and the inner loop
  /// run at every update (outer sample time = N x the update dt; scenario key outer_sample_time).
  int outer_decimation = 1;
  /// State-dependent perturbation bounds of the inner loop (where delta1 enters) and of the
  /// buoyancy loop (delta2), added to that loop's constant variable-gain bounds. Inactive (all
  /// zero) by default; an active model needs Algorithm::variable_gain in its loop.
  DisturbanceBoundModel<Scalar> inner_bounds{};
  DisturbanceBoundModel<Scalar> buoyancy_bounds{};
  OuterLaw outer_law = OuterLaw::super_twisting;
  /// outer_law = lqi (k1 = k2 = 0, C = 0) or sliding: designed for T = outer_decimation dt.
  DiscreteSlidingParams<Scalar> sliding{};
  PilotPitchParams<Scalar> pilot{};  ///< outer_law = pilot

  Status validate() const noexcept {
    using aug::detail::is_finite;
    if (!is_finite(c1) || !(c1 > Scalar(0)))
      return Error{"c1", "must be positive and finite", static_cast<double>(c1)};
    if (!is_finite(k_xi) || !(k_xi > Scalar(0)))
      return Error{"k_xi", "compensator pole must be positive and finite",
                   static_cast<double>(k_xi)};
    if (!is_finite(c_r) || !(c_r > Scalar(0)))
      return Error{"c_r", "must be positive and finite", static_cast<double>(c_r)};
    if (!is_finite(r_p1_max) || !(r_p1_max > Scalar(0)))
      return Error{"r_p1_max", "rail must be positive and finite", static_cast<double>(r_p1_max)};
    if (!(w1_max > Scalar(0)))
      return Error{"w1_max", "must be > 0 (infinity for no limit)", static_cast<double>(w1_max)};
    if (!(outer_decimation >= 1))
      return Error{"outer_decimation", "must be a whole number >= 1 (updates per outer sample)",
                   static_cast<double>(outer_decimation)};
    if (!(saturation_time > Scalar(0)))
      return Error{"saturation_time", "must be > 0 (infinity: never)",
                   static_cast<double>(saturation_time)};
    Status st = nominal.validate();
    if (st) st = outer.validate();
    if (st) st = filter.validate();
    if (st) st = inner.validate();
    if (st) st = buoyancy.validate();
    if (st) st = inner_bounds.validate();
    if (st) st = buoyancy_bounds.validate();
    if (st) st = validate_outer_law();
    if (st && inner_bounds.active() && inner.kind != Algorithm::variable_gain)
      return Error{"inner_bounds", "state-dependent bounds need the variable_gain algorithm",
                   static_cast<double>(inner.kind)};
    if (st && buoyancy_bounds.active() && buoyancy.algorithm.kind != Algorithm::variable_gain)
      return Error{"buoyancy_bounds", "state-dependent bounds need the variable_gain algorithm",
                   static_cast<double>(buoyancy.algorithm.kind)};
    return st;
  }

  // Out of line: keeps the law's checks off the stack frame of init() (MCU start-up stack).
  [[gnu::noinline]] Status validate_outer_law() const noexcept {
    if (outer_law == OuterLaw::lqi || outer_law == OuterLaw::sliding) return sliding.validate();
    if (outer_law == OuterLaw::pilot) return pilot.validate();
    return Ok{};
  }
};

}  // namespace aug::control

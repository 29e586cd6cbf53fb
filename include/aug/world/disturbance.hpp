// SPDX-License-Identifier: MIT
#pragma once
// Disturbances of the simulated world, never of the controller:
// - the paper's matched ones (Results section): delta1 = a1 theta sin(omega t) adds to w1
//   [m/s^2], delta2 = a2 m_b sin(omega t) adds to u_b [kg/s]. The paper's scenario: a1 = 5 1/s^2
//   per rad, a2 = 0.1 1/s, omega = pi rad/s. The inner (mass) loop sees delta1, not the pitch loop;
// - a pitch moment M_d(t) [N m, nose up positive] added to the hydrodynamic moment, where the
//   outer (pitch) loop sees it: a step of moment_step from moment_step_time on, plus a sinusoid
//   of moment_amplitude and moment_period (a slowly varying trim moment: a fouled or damaged fin,
//   a shifting payload). Holding the pitch against it takes the mass M_d / (m_p g cos theta)
//   further forward.

#include <cmath>
#include <cstddef>

#include "aug/core/result.hpp"
#include "aug/model/parameters.hpp"
#include "aug/model/state.hpp"

namespace aug::sim {

struct Disturbance {
  double a1 = 0.0;                        ///< delta1 amplitude per rad of pitch [m/s^2/rad]
  double a2 = 0.0;                        ///< delta2 amplitude per kg of ballast [1/s]
  double omega = 3.14159265358979323846;  ///< angular frequency [rad/s]
  double moment_step = 0.0;               ///< pitch moment from moment_step_time on [N m]
  double moment_step_time = 0.0;          ///< [s]
  double moment_amplitude = 0.0;          ///< amplitude of the sinusoidal pitch moment [N m]
  double moment_period = 60.0;            ///< its period [s], > 0

  double delta1(double t, const GliderState<double>& x) const noexcept {
    return a1 * x[state::theta] * std::sin(omega * t);
  }
  double delta2(double t, const GliderState<double>& x) const noexcept {
    return a2 * x[state::m_b] * std::sin(omega * t);
  }
  [[nodiscard]] Status validate() const noexcept {
    const struct {
      const char* name;
      double value;
    } finite[] = {{"disturbance.a1", a1},
                  {"disturbance.a2", a2},
                  {"disturbance.omega", omega},
                  {"disturbance.moment_step", moment_step},
                  {"disturbance.moment_step_time", moment_step_time},
                  {"disturbance.moment_amplitude", moment_amplitude}};
    for (const auto& f : finite)
      if (!std::isfinite(f.value)) return Error{f.name, "must be finite", f.value};
    if (!(moment_period > 0.0) || !std::isfinite(moment_period))
      return Error{"disturbance.moment_period", "must be finite and > 0", moment_period};
    return Ok{};
  }

  /// The pitch moment M_d(t) [N m].
  double moment(double t) const noexcept {
    double m = t >= moment_step_time ? moment_step : 0.0;
    if (moment_amplitude != 0.0)
      m += moment_amplitude * std::sin(2.0 * 3.14159265358979323846 * t / moment_period);
    return m;
  }
  bool has_moment() const noexcept { return moment_step != 0.0 || moment_amplitude != 0.0; }
  GliderInput<double> input(double t, const GliderState<double>& x) const noexcept {
    if (a1 == 0.0 && a2 == 0.0) return GliderInput<double>::Zero();  // no sin() per evaluation
    return GliderInput<double>(delta1(t, x), delta2(t, x));
  }
};

/// At time t the plant changes, in one of two ways (the controller's model never changes):
/// - hydro_factor (parameter = kGliderParameterCount, the default): every hydrodynamic
///   coefficient becomes `hydro_factor` times the plant's coefficient at t = 0;
/// - one parameter (ParameterEvent::set): field `parameter` of kGliderParameterFields becomes
///   `value`; the others keep their current values.
struct ParameterEvent {
  double t = 0.0;             ///< [s]
  double hydro_factor = 1.0;  ///< multiplies every coefficient of the plant at t = 0
  std::size_t parameter = kGliderParameterCount;  ///< index in kGliderParameterFields, or none
  double value = 0.0;  ///< the parameter's new value [its unit in kGliderParameterFields]

  /// At t, parameter `index` (of kGliderParameterFields) of the plant becomes `value`.
  static ParameterEvent set(double t, std::size_t index, double value) noexcept {
    ParameterEvent e;
    e.t = t;
    e.parameter = index;
    e.value = value;
    return e;
  }
  /// Sets one parameter (else scales the hydrodynamics).
  bool sets_parameter() const noexcept { return parameter < kGliderParameterCount; }

  /// The plant's parameters once this event has acted on `current`; `initial` are the plant's
  /// parameters at t = 0 (what hydro_factor scales).
  GliderParameters<double> applied(const GliderParameters<double>& current,
                                   const GliderParameters<double>& initial) const noexcept {
    GliderParameters<double> p = current;
    if (sets_parameter())
      kGliderParameterFields<double>[parameter].of(p) = value;
    else
      p.hydro = initial.hydro.scaled(hydro_factor);
    return p;
  }
};

}  // namespace aug::sim

// SPDX-License-Identifier: MIT
#pragma once
// The cascade a run flies, made complete in one place: cascade_params() takes the file's settings
// (CascadeSpec) and adds what depends on the run: the outer loop's decimation at the run's sample
// times, the pump's hysteresis from the run's ballast sensor, and the outer law designed for the
// run's outer sample time and reference trim.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "aug/control/cascade_zeros.hpp"
#include "aug/core/error_message.hpp"
#include "aug/scenario/names.hpp"
#include "aug/scenario/run_trims.hpp"
#include "aug/scenario/scenario.hpp"

namespace aug::sim {

/// The outer law of cascade `spec` (lqi or sliding) designed for this run: its sample time T =
/// the outer sample time (after any command-line change), the model's trim of the reference, the
/// cascade's command filter and rail. One design function, so the gains always fit the rate
/// flown. The LQI is the sliding law with k1 = k2 = 0 and no surface (the same commands).
inline Expected<control::DiscreteSlidingParams<double>> design_outer_law(
    const Scenario& sc, const RunTrims& trims, const CascadeSpec& spec,
    const control::CascadeParams<double>& p) {
  control::DiscreteSlidingDesign d = spec.outer_design;
  d.lqi.T = p.outer_decimation * sc.loop.sample_time;
  d.lqi.nominal = p.nominal;
  d.lqi.trim = trims.reference;
  // A servo drive takes the mass to its setpoint (the held model) and reaches T x its speed in a
  // cycle; ideal drives follow the cascade's command filter.
  const ActuatorSpec& drive = sc.loop.actuators;
  d.lqi.mass = drive.servo() ? MassModel::held : MassModel::command_filter;
  // The window is kept 1.5 deadbands wide at least: a command within the deadband of the mass
  // never starts the drive (at T = 0.25 s one cycle's travel is 0.64 mm of a 1 mm deadband).
  if (drive.servo())
    d.lqi.drive_reach = std::max(d.lqi.T * drive.mass_speed, 1.5 * drive.mass_deadband);
  d.lqi.filter = p.filter;
  d.lqi.r_p1_max = p.r_p1_max;
  if (!(d.lqi.q_theta > 0)) d.lqi.q_theta = lqi_q_theta(d.lqi.T);
  const auto fail = [&](const char* table, const Error& e) {
    char t[32];
    std::snprintf(t, sizeof t, "%.6g", d.lqi.T);
    return Failure{"cascade." + spec.name + "." + table + ": the design at T = " + t +
                   " s failed: " + to_message(e)};
  };
  control::DiscreteSlidingParams<double> out;
  if (p.outer_law == control::OuterLaw::sliding) {
    const auto designed = control::design_discrete_sliding<double>(d);
    if (!designed) return fail("sliding", designed.error());
    out = designed.value().params;
  } else {
    const auto designed = control::design_lqi<double>(d.lqi);
    if (!designed) return fail("lqi", designed.error());
    out.lqi = designed.value().params;  // C = 0, lambda = 0, k1 = k2 = 0: the LQI
  }
  // The holding law for the noise the run's sensors declare (ideal drives: with a servo's
  // deadband it is not measured yet).
  if (spec.holding && !drive.servo()) {
    const auto& s = sc.loop.sensors.by_state;
    control::PitchNoise noise;
    noise.theta = s[state::theta].sigma;
    noise.omega2 = s[state::omega2].sigma;
    noise.v1 = s[state::v1].sigma;
    noise.v3 = s[state::v3].sigma;
    noise.r_p1 = s[state::r_p1].sigma;
    noise.r_p1_dot = s[state::r_p1_dot].sigma;
    const auto hold = control::design_holding<double>(d.lqi, noise);
    if (!hold) return fail("lqi", hold.error());
    out.hold = hold.value().params;
  }
  return out;
}

/// The volume law's hysteresis when the file gives none: five standard deviations of the
/// ballast sensor's noise (the noise alone starts the pump once in ~1.7 million samples), at
/// least 1 g.
inline double pump_hysteresis(const Scenario& sc) {
  return std::max(5 * sc.loop.sensors.by_state[state::m_b].sigma, 1e-3);
}

/// The complete parameters of cascade `spec` for a run of `sc` (after any command-line change),
/// or a Failure naming the key: an outer sample time that is no whole multiple of the sample
/// time, a sampled law in continuous mode, a failed outer-law design, or (the sliding outer loop)
/// a k_xi past the edge of minimum phase at either end of the manoeuvre
/// (control/cascade_zeros.hpp).
inline Expected<control::CascadeParams<double>> cascade_params(const Scenario& sc,
                                                               const CascadeSpec& spec,
                                                               const RunTrims& trims) {
  const std::string key = "cascade." + spec.name;
  control::CascadeParams<double> p = spec.params;
  const Result<int> decimation = outer_decimation(sc, &spec);
  if (!decimation)
    return Failure{(spec.outer_sample_time > 0 ? key + "." : "") + to_message(decimation.error())};
  p.outer_decimation = decimation.value();
  const bool continuous = sc.loop.mode == Mode::continuous;
  if (p.outer_law != control::OuterLaw::super_twisting && continuous)
    return Failure{key + ": outer_law = " + std::string(name_of(p.outer_law)) +
                   " is a sampled law: mode continuous cannot fly it"};
  if (p.buoyancy.law == control::BuoyancyLaw::volume) {
    if (continuous)
      return Failure{key +
                     ".buoyancy: law = volume is a sampled law: mode continuous cannot fly "
                     "it"};
    p.buoyancy.hysteresis =
        std::isnan(spec.pump_hysteresis) ? pump_hysteresis(sc) : spec.pump_hysteresis;
  }
  if (p.outer_law == control::OuterLaw::lqi || p.outer_law == control::OuterLaw::sliding) {
    auto designed = design_outer_law(sc, trims, spec, p);
    if (!designed) return designed.failure();
    p.sliding = designed.value();
  }
  if (p.outer_law == control::OuterLaw::super_twisting) {
    const Result<Trim<double>> ends[2] = {trims.believed, trims.reference};
    for (const auto& trim : ends) {
      if (!trim) continue;  // only the plant reaches the initial glide: nothing of the model's
      if (const Status st = control::check_minimum_phase(p, trim.value()); !st)
        return Failure{key + ".k_xi: " + to_message(st.error())};
    }
  }
  if (const Status st = p.validate(); !st) return Failure{key + ": " + to_message(st.error())};
  return p;
}

}  // namespace aug::sim

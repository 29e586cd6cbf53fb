// SPDX-License-Identifier: MIT
#pragma once
// The scenario file's keys (docs/scenarios.md), one row per key: the TOML key, the name its
// validator reports in Error::field, and the field it fills. The readers read through these rows
// and map a validator's error back through them, so an error names the key the user wrote.

#include <limits>
#include <string>
#include <type_traits>

#include "../toml_section.hpp"
#include "aug/scenario/scenario.hpp"

namespace aug::apps::scenario {

using AlgorithmParams = control::AlgorithmParams<double>;
using CascadeParams = control::CascadeParams<double>;

/// Actuator limits of [actuators] (used by the cascade; the paper's law runs without limits).
struct Actuators {
  double r_p1_max = 0.1, r_p1_dot_max = 0.05, w1_max = 4.0, u_b_max = 0.025;
  double m_b_min = 0.0, m_b_max = 2.0;
  double saturation_time = 5.0;  ///< [s] at a limit before the run is flagged saturated
  bool servo = false;            ///< model = "servo": the drives of aug/world/actuators.hpp
};

// clang-format off

/// Top-level keys of the loop; `field`: ClosedLoopOptions::validate's names.
inline constexpr Key<sim::Scenario> kLoopKeys[] = {
    {"duration", "duration", [](sim::Scenario& s) -> double& { return s.loop.duration; }, Read::positive},
    {"sample_time", "sample_time", [](sim::Scenario& s) -> double& { return s.loop.sample_time; }, Read::positive},
    {"outer_sample_time", "outer_sample_time"},
    {"rk4_substeps", "rk4_substeps"},
    {"events", "events.t"},
    {"events", "events.parameter"},
    {"events", "events.value"},
    {"events", "events.hydro_factor"},
};

/// [reference] pitch shaping (PitchReferenceShaperParams; rates in degrees in the file).
inline constexpr Key<control::PitchReferenceShaperParams<double>> kShapingKeys[] = {
    {"shaping_omega", "omega", [](auto& p) -> double& { return p.omega; }, Read::positive},
    {"shaping_rate_max_deg", "rate_max", [](auto& p) -> double& { return p.rate_max; }, Read::positive, kDeg},
    {"shaping_accel_max_deg", "accel_max", [](auto& p) -> double& { return p.accel_max; }, Read::positive, kDeg},
};

/// [sensors.<quantity>] (SensorModel); delay is a whole number, read by hand.
inline constexpr Key<sim::SensorModel> kSensorKeys[] = {
    {"sigma", "sigma", [](auto& m) -> double& { return m.sigma; }},
    {"bias", "bias", [](auto& m) -> double& { return m.bias; }},
    {"quantum", "quantum", [](auto& m) -> double& { return m.quantum; }},
    {"delay", "delay"},
};

inline constexpr Key<sim::Disturbance> kDisturbanceKeys[] = {
    {"a1", "disturbance.a1", [](auto& d) -> double& { return d.a1; }},
    {"a2", "disturbance.a2", [](auto& d) -> double& { return d.a2; }},
    {"omega", "disturbance.omega", [](auto& d) -> double& { return d.omega; }},
    {"moment_step", "disturbance.moment_step", [](auto& d) -> double& { return d.moment_step; }},
    {"moment_step_time", "disturbance.moment_step_time",
     [](auto& d) -> double& { return d.moment_step_time; }},
    {"moment_amplitude", "disturbance.moment_amplitude",
     [](auto& d) -> double& { return d.moment_amplitude; }},
    {"moment_period", "disturbance.moment_period",
     [](auto& d) -> double& { return d.moment_period; }, Read::positive},
};

/// [ocean]: the density (rho_surface ... width: the thermocline's) and its changes.
inline constexpr Key<sim::Ocean> kOceanKeys[] = {
    {"rho", "ocean.rho", [](auto& o) -> double& { return o.rho_ref; }, Read::positive},
    {"rho_surface", "ocean.rho_surface", [](auto& o) -> double& { return o.rho_surface; }, Read::positive},
    {"d_rho", "ocean.d_rho", [](auto& o) -> double& { return o.d_rho; }},
    {"z_c", "ocean.z_c", [](auto& o) -> double& { return o.z_c; }},
    {"width", "ocean.width", [](auto& o) -> double& { return o.width; }, Read::positive},
    {"density", "ocean.density"},
    {"density", "ocean.density.depth"},
    {"density", "ocean.density.rho"},
    {"change_rho", "ocean.change_rho", [](auto& o) -> double& { return o.change_rho; }},
    {"change_start", "ocean.change_start", [](auto& o) -> double& { return o.change_start; }},
    {"change_duration", "ocean.change_duration", [](auto& o) -> double& { return o.change_duration; }},
    {"compressibility", "ocean.compressibility", [](auto& o) -> double& { return o.compressibility; }},
    {"thermal_expansion", "ocean.thermal_expansion", [](auto& o) -> double& { return o.thermal_expansion; }},
    {"d_temperature", "ocean.d_temperature", [](auto& o) -> double& { return o.d_temperature; }},
};

/// [ocean.vertical_velocity]; the phase (phase_deg or seed) is read by hand.
inline constexpr Key<sim::VerticalVelocity> kVerticalVelocityKeys[] = {
    {"amplitude", "ocean.vertical_velocity.amplitude", [](auto& v) -> double& { return v.amplitude; }, Read::required_number},
    {"wavelength", "ocean.vertical_velocity.wavelength", [](auto& v) -> double& { return v.wavelength; }, Read::positive},
    {"period", "ocean.vertical_velocity.period", [](auto& v) -> double& { return v.period; }},
    {"phase_deg", "ocean.vertical_velocity.phase"},
};

/// [ocean.current]: u (uniform) or [[ocean.current.profile]] points.
inline constexpr Key<sim::HorizontalCurrent> kCurrentKeys[] = {
    {"u", "ocean.current.u", [](auto& c) -> double& { return c.uniform; }},
    {"profile", "ocean.current.profile"},
    {"profile", "ocean.current.profile.depth"},
    {"profile", "ocean.current.profile.u"},
};

/// [ocean.waves]; the phase (phase_deg or seed) is read by hand.
inline constexpr Key<sim::SurfaceWave> kWaveKeys[] = {
    {"amplitude", "ocean.waves.amplitude", [](auto& w) -> double& { return w.amplitude; }, Read::required_number},
    {"period", "ocean.waves.period", [](auto& w) -> double& { return w.period; }, Read::positive},
    {"phase_deg", "ocean.waves.phase"},
};

inline constexpr Key<sim::EnvelopeLimits> kEnvelopeKeys[] = {
    {"v1_min", "v1_min", [](auto& e) -> double& { return e.v1_min; }},
    {"alpha_max_deg", "alpha_max", [](auto& e) -> double& { return e.alpha_max; }, Read::positive, kDeg},
    {"r_p1_max", "r_p1_max", [](auto& e) -> double& { return e.r_p1_max; }, Read::positive},
    {"sea_floor", "sea_floor", [](auto& e) -> double& { return e.sea_floor; }, Read::positive},
};

/// [actuators]; `field`: the name CascadeParams::validate gives the limit the key sets.
inline constexpr Key<Actuators> kActuatorKeys[] = {
    {"r_p1_max", "r_p1_max", [](auto& a) -> double& { return a.r_p1_max; }, Read::positive},
    {"r_p1_dot_max", "rate_max", [](auto& a) -> double& { return a.r_p1_dot_max; }, Read::positive},
    {"w1_max", "w1_max", [](auto& a) -> double& { return a.w1_max; }, Read::positive},
    {"u_b_max", "u_b_max", [](auto& a) -> double& { return a.u_b_max; }, Read::positive},
    {"m_b_min", "m_b_min", [](auto& a) -> double& { return a.m_b_min; }},
    {"m_b_max", "m_b_max", [](auto& a) -> double& { return a.m_b_max; }, Read::positive},
    {"saturation_time", "saturation_time", [](auto& a) -> double& { return a.saturation_time; }, Read::positive},
};

/// [actuators] model = "servo" (ActuatorSpec); the rail, speed and tank are kActuatorKeys'.
inline constexpr Key<sim::ActuatorSpec> kServoKeys[] = {
    {"mass_deadband", "actuators.mass_deadband", [](auto& s) -> double& { return s.mass_deadband; }},
    {"mass_backlash", "actuators.mass_backlash", [](auto& s) -> double& { return s.mass_backlash; }},
    {"pump_deadband", "actuators.pump_deadband", [](auto& s) -> double& { return s.pump_deadband; }},
    {"pump_rate", "actuators.pump_rate"},
    {"pump_table", "actuators.pump_rate.depth"},
    {"pump_table", "actuators.pump_rate.rate"},
    {"r_p1_max", "actuators.r_p1_max"},
    {"r_p1_dot_max", "actuators.mass_speed"},
    {"m_b_max", "actuators.m_b_max"},
};

/// [guidance] (VerticalSpeedGuidanceParams); its tank is [actuators]', bounded by delta_max.
inline constexpr Key<control::VerticalSpeedGuidanceParams<double>> kGuidanceKeys[] = {
    {"vertical_speed", "vertical_speed"},
    {"k_p", "k_p", [](auto& p) -> double& { return p.k_p; }},
    {"k_i", "k_i", [](auto& p) -> double& { return p.k_i; }},
    {"tau", "tau", [](auto& p) -> double& { return p.tau; }},
    {"delta_max", "delta_max", [](auto& p) -> double& { return p.delta_max; }, Read::positive},
    {"delta_max", "m_b_max"},
};

inline constexpr Key<sim::EnergyModel> kEnergyKeys[] = {
    {"pump_efficiency", "energy.pump_efficiency", [](auto& e) -> double& { return e.pump_efficiency; }},
    {"valve_power", "energy.valve_power", [](auto& e) -> double& { return e.valve_power; }},
    {"valve_rate", "energy.valve_rate", [](auto& e) -> double& { return e.valve_rate; }},
    {"drive_efficiency", "energy.drive_efficiency", [](auto& e) -> double& { return e.drive_efficiency; }},
    {"regeneration", "energy.regeneration"},  // a flag
    {"regeneration_efficiency", "energy.regeneration_efficiency", [](auto& e) -> double& { return e.regeneration_efficiency; }},
    {"hotel_power", "energy.hotel_power", [](auto& e) -> double& { return e.hotel_power; }},
    {"deadband", "energy.deadband", [](auto& e) -> double& { return e.deadband; }},
};

/// [cvode] (CvodeOptions); the whole numbers and choices are read by hand.
inline constexpr Key<sim::CvodeOptions> kCvodeKeys[] = {
    {"rtol", "rtol", [](auto& c) -> double& { return c.rtol; }, Read::positive},
    {"atol", "atol", [](auto& c) -> double& { return c.atol; }, Read::positive},
    {"max_steps", "max_steps"},
    {"max_step", "max_step", [](auto& c) -> double& { return c.max_step; }},
    {"max_order", "max_order"},
    {"jacobian_reuse", "jacobian_reuse"},
    {"initial_step", "initial_step", [](auto& c) -> double& { return c.initial_step; }},
};

/// [controllers.<name>]: the paper's single loop (SingleLoopParams).
inline constexpr Key<control::SingleLoopParams<double>> kSingleLoopKeys[] = {
    {"c1", "c1", [](auto& p) -> double& { return p.pitch.c1; }, Read::required_positive},
};

/// [cascade.<name>]'s own gains (CascadeParams); the limits are kActuatorKeys'.
inline constexpr Key<CascadeParams> kCascadeKeys[] = {
    {"c1", "c1", [](auto& p) -> double& { return p.c1; }, Read::required_positive, 1, true},
    {"c_r", "c_r", [](auto& p) -> double& { return p.c_r; }, Read::required_positive, 1, true},
    {"k_xi", "k_xi", [](auto& p) -> double& { return p.k_xi; }, Read::positive, 1, true},
    {"filter_omega", "omega_f", [](auto& p) -> double& { return p.filter.omega_f; }, Read::positive, 1, true},
    {"filter_zeta", "zeta", [](auto& p) -> double& { return p.filter.zeta; }, Read::positive},
};

/// The cascade's loops: [cascade.<name>.outer], .inner and .buoyancy.
struct LoopKey {
  const char* key;
  AlgorithmParams& (*of)(CascadeParams&);
};
inline constexpr LoopKey kCascadeLoops[] = {
    {"outer", [](CascadeParams& p) -> AlgorithmParams& { return p.outer; }},
    {"inner", [](CascadeParams& p) -> AlgorithmParams& { return p.inner; }},
    {"buoyancy", [](CascadeParams& p) -> AlgorithmParams& { return p.buoyancy.algorithm; }},
};

/// A variable_gain loop's state-dependent bounds (DisturbanceBoundModel).
inline constexpr Key<control::DisturbanceBoundModel<double>> kBoundKeys[] = {
    {"g1_theta", "g1_theta", [](auto& b) -> double& { return b.g1_theta; }},
    {"g1_omega2", "g1_omega2", [](auto& b) -> double& { return b.g1_omega2; }},
    {"g1_m_b", "g1_m_b", [](auto& b) -> double& { return b.g1_m_b; }},
    {"g2_theta", "g2_theta", [](auto& b) -> double& { return b.g2_theta; }},
    {"g2_omega2", "g2_omega2", [](auto& b) -> double& { return b.g2_omega2; }},
    {"g2_m_b", "g2_m_b", [](auto& b) -> double& { return b.g2_m_b; }},
};

// clang-format on

/// A loop's gains are its algorithm's (each Params' gain_fields(), aug/control/gain_field.hpp):
/// the row of one, as the reader reads it.
template <class Params>
Key<Params> gain_key(const control::GainField<Params>& g) {
  const Read read = g.rule == control::GainRule::required_positive ? Read::required_positive
                    : g.rule == control::GainRule::non_negative    ? Read::nonnegative
                                                                   : Read::number;
  return {g.name, g.name, g.of, read, 1, g.tunable};
}

/// Where gain `key` of a loop's active algorithm lives (nullptr: that algorithm has no such
/// gain; tunable_only: none a tuner may not vary).
inline double* algorithm_gain(AlgorithmParams& a, const std::string& key,
                              bool tunable_only = false) {
  double* found = nullptr;
  control::visit_params(a, [&](auto& params) {
    for (const auto& g : std::decay_t<decltype(params)>::gain_fields())
      if (key == g.name && (g.tunable || !tunable_only)) found = &g.of(params);
  });
  return found;
}

}  // namespace aug::apps::scenario

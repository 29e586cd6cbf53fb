// SPDX-License-Identifier: MIT
#pragma once
// One row of a glider simulation trace and the one declaration of its columns (name, unit,
// meaning, accessor): the CSV header and rows, `aug_sim --list-columns`, the docs table and the
// plot tool all come from `Columns<TraceRow>::list`. Adding a column is one line there.

#include <array>
#include <limits>

#include "aug/model/state.hpp"
#include "aug/record/columns.hpp"

namespace aug::sim {

struct TraceRow {
  double t = 0;                                         ///< [s]
  GliderState<double> x = GliderState<double>::Zero();  ///< theta .. z (the true state)
  /// What the control law used: the sensors' reading, or the estimator's state [SI units].
  GliderState<double> x_seen = GliderState<double>::Zero();
  double m_em = 0, alpha = 0, xi = 0, V = 0;  ///< derived outputs [kg, rad, rad, m/s]
  double theta_ref = 0, m_em_ref = 0;         ///< references [rad, kg]
  double theta_target = 0;  ///< the pitch of the reference trim, where theta_ref is shaped to [rad]
  double w1 = 0, u_b = 0;   ///< controller commands, held until the next row [m/s^2, kg/s]
  double delta1 = 0, delta2 = 0;  ///< disturbances added to w1, u_b at t [m/s^2, kg/s]
  double M_d = 0;                 ///< pitch moment disturbance at t [N m]
  double s1 = 0, s2 = 0;          ///< sliding variables [rad/s, kg]
  double z1 = 0, z2 = 0;          ///< super-twisting integrals of the pitch and buoyancy loops
  double s_m = 0;                 ///< inner mass-position surface of the cascade [m/s]
  double saturated = 0;           ///< 1 once an actuator sat at its limit too long, else 0
  double margin = 0;              ///< authority the inner and buoyancy loops use (cascade)
  // The ocean (aug/world/ocean.hpp) and the vertical speed.
  double rho = 1025;   ///< water density at the hull [kg/m^3]
  double m_df = 0;     ///< displaced-fluid mass the plant sees [kg]
  double w_water = 0;  ///< vertical water velocity at the hull, down positive [m/s]
  double z_dot = 0;    ///< depth rate over ground, down positive [m/s]
  double z_dot_ref = std::numeric_limits<double>::quiet_NaN();  ///< guidance command, or the trim's
                                                                ///< depth rate [m/s]
  double u_water = 0;  ///< horizontal water velocity (current + waves) at the hull [m/s]
  // The mission (aug/mission/mission.hpp); a single manoeuvre is one leg of yo 0.
  double leg = 0;        ///< 0 dive, 1 climb, 2 surfacing
  double yo = 0;         ///< yo number (1-based; 0 without a mission)
  double xi_target = 0;  ///< the leg's glide angle reference [rad]
  double z_target = 0;   ///< depth where the leg inflects [m] (0 without a mission)
  // Energy drawn since t = 0 (aug/mission/energy.hpp) [J].
  double E_pump = 0, E_drive = 0, E_hotel = 0;
};

template <>
struct Columns<TraceRow> {
  using R = TraceRow;
  static constexpr std::array<Column<R>, 50> list{{
      {"t", "s", "time", [](const R& r) { return r.t; }},
      {"theta", "rad", "pitch angle", [](const R& r) { return r.x[state::theta]; }},
      {"omega2", "rad/s", "pitch rate", [](const R& r) { return r.x[state::omega2]; }},
      {"v1", "m/s", "hull-frame velocity, forward", [](const R& r) { return r.x[state::v1]; }},
      {"v3", "m/s", "hull-frame velocity, down", [](const R& r) { return r.x[state::v3]; }},
      {"r_p1", "m", "moving-mass position", [](const R& r) { return r.x[state::r_p1]; }},
      {"r_p1_dot", "m/s", "moving-mass speed", [](const R& r) { return r.x[state::r_p1_dot]; }},
      {"m_b", "kg", "ballast mass", [](const R& r) { return r.x[state::m_b]; }},
      {"x", "m", "horizontal position", [](const R& r) { return r.x[state::x]; }},
      {"z", "m", "depth (down positive)", [](const R& r) { return r.x[state::z]; }},
      {"m_em", "kg", "net buoyancy, heavy positive", [](const R& r) { return r.m_em; }},
      {"alpha", "rad", "angle of attack (through the water)", [](const R& r) { return r.alpha; }},
      {"xi", "rad", "glide angle through the water", [](const R& r) { return r.xi; }},
      {"V", "m/s", "speed through the water", [](const R& r) { return r.V; }},
      {"theta_ref", "rad", "pitch reference theta_d the controller tracks",
       [](const R& r) { return r.theta_ref; }},
      {"m_em_ref", "kg", "net-buoyancy reference", [](const R& r) { return r.m_em_ref; }},
      {"theta_target", "rad", "pitch of the reference trim (theta_ref is shaped towards it)",
       [](const R& r) { return r.theta_target; }},
      {"w1", "m/s^2", "moving-mass acceleration command, held until the next row",
       [](const R& r) { return r.w1; }},
      {"u_b", "kg/s", "ballast-rate command, held until the next row",
       [](const R& r) { return r.u_b; }},
      {"delta1", "m/s^2", "disturbance added to w1 at t", [](const R& r) { return r.delta1; }},
      {"delta2", "kg/s", "disturbance added to u_b at t", [](const R& r) { return r.delta2; }},
      {"M_d", "N m", "pitch moment disturbance at t, nose up positive",
       [](const R& r) { return r.M_d; }},
      {"s1", "rad/s", "pitch sliding variable", [](const R& r) { return r.s1; }},
      {"s2", "kg", "buoyancy sliding variable", [](const R& r) { return r.s2; }},
      {"z1", "rad/s^2 or m/s^2",
       "pitch super-twisting integral used for this row's output (cascade outer loop: rad/s^2; "
       "paper law: m/s^2)",
       [](const R& r) { return r.z1; }},
      {"z2", "kg/s", "buoyancy super-twisting integral used for this row's output",
       [](const R& r) { return r.z2; }},
      {"s_m", "m/s", "inner mass-position surface of the cascade (0 for the paper's law)",
       [](const R& r) { return r.s_m; }},
      {"saturated", "1", "1 once an actuator has sat at its limit longer than saturation_time",
       [](const R& r) { return r.saturated; }},
      {"margin", "1",
       "max over the cascade's inner and buoyancy loops of |u_eq + z| / limit (0: no limit)",
       [](const R& r) { return r.margin; }},
      {"theta_seen", "rad", "pitch the control law used (sensor reading or estimate)",
       [](const R& r) { return r.x_seen[state::theta]; }},
      {"omega2_seen", "rad/s", "pitch rate the control law used",
       [](const R& r) { return r.x_seen[state::omega2]; }},
      {"v1_seen", "m/s", "forward velocity the control law used",
       [](const R& r) { return r.x_seen[state::v1]; }},
      {"v3_seen", "m/s", "downward velocity the control law used",
       [](const R& r) { return r.x_seen[state::v3]; }},
      {"r_p1_seen", "m", "mass position the control law used",
       [](const R& r) { return r.x_seen[state::r_p1]; }},
      {"r_p1_dot_seen", "m/s", "mass speed the control law used",
       [](const R& r) { return r.x_seen[state::r_p1_dot]; }},
      {"m_b_seen", "kg", "ballast mass the control law used",
       [](const R& r) { return r.x_seen[state::m_b]; }},
      {"z_seen", "m", "depth the control law used", [](const R& r) { return r.x_seen[state::z]; }},
      {"rho", "kg/m^3", "water density at the hull", [](const R& r) { return r.rho; }},
      {"m_df", "kg", "displaced-fluid mass the plant sees (density x hull volume)",
       [](const R& r) { return r.m_df; }},
      {"w_water", "m/s", "vertical water velocity at the hull, down positive",
       [](const R& r) { return r.w_water; }},
      {"z_dot", "m/s", "depth rate over ground, down positive", [](const R& r) { return r.z_dot; }},
      {"z_dot_ref", "m/s",
       "depth-rate command of the guidance loop; without guidance the reference trim's depth rate",
       [](const R& r) { return r.z_dot_ref; }},
      {"u_water", "m/s", "horizontal water velocity at the hull (current and waves)",
       [](const R& r) { return r.u_water; }},
      {"leg", "1", "mission leg: 0 dive, 1 climb, 2 surfacing (a single manoeuvre: its sign)",
       [](const R& r) { return r.leg; }},
      {"yo", "1", "mission yo number, from 1 (0 without a mission)",
       [](const R& r) { return r.yo; }},
      {"xi_target", "rad", "the leg's glide-angle reference",
       [](const R& r) { return r.xi_target; }},
      {"z_target", "m", "depth where the leg inflects (z_dive, z_climb; 0 without a mission)",
       [](const R& r) { return r.z_target; }},
      {"E_pump", "J", "buoyancy-pump energy since t = 0", [](const R& r) { return r.E_pump; }},
      {"E_drive", "J", "moving-mass drive energy since t = 0",
       [](const R& r) { return r.E_drive; }},
      {"E_hotel", "J", "hotel-load energy since t = 0", [](const R& r) { return r.E_hotel; }},
  }};
};

}  // namespace aug::sim

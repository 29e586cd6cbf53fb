// SPDX-License-Identifier: MIT
#pragma once
// [actuators]: the limits the cascade commands within, the drives (model = "servo",
// docs/actuators.md), and the check that a glide's trim is within their reach
// (aug/model/actuator_reach.hpp).

#include <cstdio>
#include <string>

#include "../toml_section.hpp"
#include "aug/model/actuator_reach.hpp"
#include "aug/scenario/scenario.hpp"
#include "keys.hpp"

namespace aug::apps::scenario {

/// The range a reference trim must lie in: the commanded rail (within kCommandRailFraction of
/// the rail: the mass overshoots its filtered reference slightly) and the tank.
inline ActuatorReach<double> reach_of(const Actuators& a) {
  return {sim::kCommandRailFraction * a.r_p1_max, a.m_b_min, a.m_b_max};
}

/// The reachable glide angles at speed V as text ("[-60.1, -6.3] and [6.3, 60.1] deg"), and the
/// reachable angle nearest to xi (NaN if none).
inline std::string reachable_range(const GliderParameters<double>& plant, double xi, double V,
                                   const Actuators& a, double& nearest) {
  const auto r = reachable_glide_angles(plant, xi, V, reach_of(a));
  nearest = r.nearest;
  std::string text;
  for (std::size_t i = 0; i < r.count; ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s[%.1f, %.1f]", text.empty() ? "" : " and ",
                  r.intervals[i].lo / kDeg, r.intervals[i].hi / kDeg);
    text += buf;
  }
  if (r.truncated) text += " and more";
  return text.empty() ? "none" : text + " deg";
}

/// The trim's needs against the actuators, for a refusal: "<what>: needs r_p1 = ... at V m/s: ".
inline std::string beyond_reach(const char* what, const Trim<double>& t, const Actuators& a,
                                double V) {
  char why[256];
  std::snprintf(why, sizeof why,
                "%s r_p1 = %.4g m (commanded rail +-%.4g m) and m_b = %.4g kg (tank %.4g..%.4g "
                "kg); reachable glide angles at %.3g m/s: ",
                what, t.r_p1, sim::kCommandRailFraction * a.r_p1_max, t.m_b, a.m_b_min, a.m_b_max,
                V);
  return why;
}

/// Refuses (or, with [reference] clip = true, clips) a glide whose trim is beyond the actuators.
inline void check_reachable(Section& s, const GliderParameters<double>& plant, sim::GlideSpec& g,
                            const Actuators& a, bool allow_clip, bool& clipped) {
  clipped = false;
  if (glide_within_reach(plant, g.glide_angle, g.speed, reach_of(a))) return;
  const auto t = compute_trim(plant, g.glide_angle, g.speed).value();
  double nearest = 0;
  const std::string range = reachable_range(plant, g.glide_angle, g.speed, a, nearest);
  if (allow_clip && std::isfinite(nearest)) {
    g.glide_angle = nearest;
    clipped = true;
    return;
  }
  s.fail("glide_angle", beyond_reach("beyond the actuators: the trim needs", t, a, g.speed) +
                            range + (allow_clip ? "" : " (or set clip = true)"));
}

/// [actuators] model = "servo" and its drive keys (docs/actuators.md); "ideal" refuses them.
inline void read_servo(Section& a, Actuators& act, sim::ActuatorSpec& spec,
                       const std::string& file) {
  spec.model = a.choice("model", sim::ActuatorModel::ideal);
  act.servo = spec.servo();
  static const char* const servo_keys[] = {"mass_deadband", "mass_backlash", "pump_rate",
                                           "pump_table", "pump_deadband"};
  if (!act.servo) {
    for (const char* k : servo_keys)
      if (a.has(k)) a.fail(k, "needs model = \"servo\" (the ideal actuators have no drive)");
    return;
  }
  spec.r_p1_max = act.r_p1_max;
  spec.mass_speed = act.r_p1_dot_max;  // the drive's constant speed
  a.read_all(kServoKeys, spec);
  spec.m_b_min = act.m_b_min;
  spec.m_b_max = act.m_b_max;
  if (a.has("pump_rate") && a.has("pump_table"))
    a.fail("pump_table", "give either pump_rate or [[actuators.pump_table]], not both");
  if (a.has("pump_rate")) spec.pump_rates = {{0.0, a.positive("pump_rate", 32)}};
  if (const toml::array* t = a.array_of_tables("pump_table")) {
    spec.pump_rates.clear();
    int i = 0;
    for (const auto& node : *t) {
      Section p(*node.as_table(), "actuators.pump_table[" + std::to_string(i++) + "]", file);
      sim::PumpRatePoint pt;
      pt.depth = p.number("depth", 0, true);
      pt.rate = p.number("rate", 0, true);
      p.done();
      spec.pump_rates.push_back(pt);
    }
  }
  if (const Status st = spec.validate(); !st) a.fail(st.error(), kServoKeys);
}

/// [actuators]: the limits, and the drives.
inline Actuators read_actuators(Section a, sim::ActuatorSpec& spec, const std::string& file) {
  Actuators act;
  a.read_all(kActuatorKeys, act);
  if (!(act.m_b_min < act.m_b_max)) a.fail("m_b_max", "must exceed m_b_min");
  read_servo(a, act, spec, file);
  a.done();
  return act;
}

}  // namespace aug::apps::scenario

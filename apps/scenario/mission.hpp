// SPDX-License-Identifier: MIT
#pragma once
// [mission]: a sawtooth of yos, each leg a steady glide of the plant and the model within the
// actuators (docs/scenarios.md); bad input refused naming the key.

#include <string>

#include "../toml_section.hpp"
#include "actuators.hpp"
#include "aug/scenario/scenario.hpp"

namespace aug::apps::scenario {

/// One leg: its glide angle and speed (prefix "dive" or "climb"), with a steady glide of the
/// plant and the model within the actuators, else refused naming the key.
inline void read_leg(Section& s, const std::string& leg, double sign, double& xi, double& V,
                     const sim::Scenario& sc, const Actuators& act) {
  const std::string angle_key = leg + "_glide_angle", speed_key = leg + "_speed";
  xi = s.number(angle_key.c_str(), 0, true) * kDeg;
  if (!(xi * sign > 0))
    s.fail(angle_key, sign < 0 ? "must be < 0 (a dive)" : "must be > 0 (a climb)");
  V = s.positive(speed_key.c_str(), 0.3);
  for (const GliderParameters<double>* p : {&sc.plant, &sc.model}) {
    const auto trim = compute_trim(*p, xi, V);
    if (!trim) {
      const Error& e = trim.error();
      s.fail(std::string(e.field) == "V_d" ? speed_key : angle_key,
             std::string("no steady glide: ") + e.reason);
    }
    if (!within_reach(trim.value(), reach_of(act))) {
      double nearest = 0;
      s.fail(angle_key, beyond_reach("infeasible leg trim: needs", trim.value(), act, V) +
                            reachable_range(*p, xi, V, act, nearest));
    }
  }
}

inline void read_mission(Section s, sim::Scenario& sc, const Actuators& act) {
  sim::MissionSpec& m = sc.mission;
  m.active = true;
  read_leg(s, "dive", -1, m.dive_glide_angle, m.dive_speed, sc, act);
  read_leg(s, "climb", +1, m.climb_glide_angle, m.climb_speed, sc, act);
  m.z_dive = s.positive("z_dive", 0, true);
  m.z_climb = s.number("z_climb", 0, true);
  if (!s.has("yos")) s.fail("yos", "missing (the number of yos, >= 1)");
  m.yos = s.whole("yos", 1, 1, 1000000);
  m.max_distance = s.positive("max_distance", m.max_distance);
  m.surface = s.flag("surface", m.surface);
  m.surface_depth = s.positive("surface_depth", m.surface_depth);
  m.transient = s.number("transient", m.transient);
  if (!(m.transient >= 0)) s.fail("transient", "must be >= 0 s");
  const std::string z_dive = Section::shortest(m.z_dive), z_climb = Section::shortest(m.z_climb);
  if (!(m.z_climb < m.z_dive))
    s.fail("z_climb", "must be shallower than z_dive = " + z_dive + " m, got " + z_climb + " m");
  if (!(m.z_climb > m.surface_depth))
    s.fail("z_climb", "must be deeper than surface_depth = " + Section::shortest(m.surface_depth) +
                          " m (else the climb surfaces before it inflects), got " + z_climb + " m");
  if (!(m.z_dive < sc.loop.envelope.sea_floor))
    s.fail("z_dive", "must be above the sea floor (envelope.sea_floor = " +
                         Section::shortest(sc.loop.envelope.sea_floor) + " m), got " + z_dive +
                         " m");
  if (!(sc.initial_depth < m.z_dive))
    s.fail("z_dive", "must be deeper than the start ([initial] depth = " +
                         Section::shortest(sc.initial_depth) + " m): the mission starts diving");
  s.done();
  sc.reference = {m.dive_glide_angle, m.dive_speed};  // the stall's speed; the first leg
}

}  // namespace aug::apps::scenario

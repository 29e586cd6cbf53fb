// SPDX-License-Identifier: MIT
#pragma once
// [stall] (speed_fraction, time) and [guidance] (vertical-speed guidance; off unless given).

#include <cmath>

#include "../toml_section.hpp"
#include "aug/scenario/scenario.hpp"
#include "keys.hpp"

namespace aug::apps::scenario {

inline void read_stall(Section st, sim::Scenario& sc) {
  sc.stall_speed_fraction = st.positive("speed_fraction", sc.stall_speed_fraction);
  if (!(sc.stall_speed_fraction < 1)) st.fail("speed_fraction", "must be in (0, 1)");
  sc.stall_time = st.positive("time", sc.stall_time);
  st.done();
}

inline void read_guidance(Section g, sim::Scenario& sc, const Actuators& act) {
  auto& p = sc.guidance;
  if (sc.mission.active) {  // each leg's command is its trim's depth rate (run.hpp LegGuided)
    if (g.has("vertical_speed"))
      g.fail("vertical_speed",
             "not with [mission]: each leg holds its own trim's depth rate (V sin|xi|)");
    p.z_dot_command = sc.mission.dive_speed * std::sin(-sc.mission.dive_glide_angle);
  } else {
    const double v = g.positive("vertical_speed", 0, true);
    p.z_dot_command = sc.reference.glide_angle < 0 ? v : -v;  // down positive: a dive sinks
  }
  g.read_all(kGuidanceKeys, p);
  p.m_b_min = act.m_b_min;
  p.m_b_max = act.m_b_max;
  if (const Status st = p.validate(); !st) g.fail(st.error(), kGuidanceKeys);
  g.done();
  sc.guided = true;
}

}  // namespace aug::apps::scenario

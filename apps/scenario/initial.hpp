// SPDX-License-Identifier: MIT
#pragma once
// [initial] (the plant's trim the run starts in, and its depth) and [reference] (the model's trim
// the controllers are asked for, clip, and the pitch shaping keys).

#include <string>

#include "../toml_section.hpp"
#include "aug/scenario/scenario.hpp"
#include "keys.hpp"

namespace aug::apps::scenario {

/// glide_angle [deg] and speed of a steady glide of `plant`, refused when it has no trim.
inline sim::GlideSpec read_glide(Section& s, const GliderParameters<double>& plant) {
  sim::GlideSpec g;
  g.glide_angle = s.number("glide_angle", 0, true) * kDeg;
  g.speed = s.positive("speed", 0.3);
  const auto trim = compute_trim(plant, g.glide_angle, g.speed);
  if (!trim) {
    const Error& e = trim.error();
    std::string why = e.reason;
    if (e.has_limit && std::string(e.field) == "xi_d")
      why += "; the shallowest feasible glide angle is " + std::to_string(e.limit / kDeg) + " deg";
    s.fail(std::string(e.field) == "V_d" ? "speed" : "glide_angle", "no steady glide: " + why);
  }
  return g;
}

/// [initial]: the plant's trim and the depth the run starts at.
inline void read_initial(Section& s, sim::Scenario& sc) {
  sc.initial = read_glide(s, sc.plant);
  sc.initial_depth = s.number("depth", 0);
  if (sc.initial_depth < 0) s.fail("depth", "must be >= 0 (below the sea surface)");
  // Beyond the deepest ocean the depth is no glider's, and g z (the pump's work) overflows.
  if (sc.initial_depth > 11000) s.fail("depth", "must be <= 11000 m (the deepest ocean)");
}

/// [reference] shaping keys: theta_d(t) shaped towards the trim's pitch (on by default).
inline void read_shaping(Section& s, sim::Scenario& sc) {
  sc.shape_pitch = s.flag("shaping", sc.shape_pitch);
  s.read_all(kShapingKeys, sc.shaping);
  if (const Status st = sc.shaping.validate(); !st) s.fail(st.error(), kShapingKeys);
}

/// [reference]: the model's trim (with [mission] the legs are the references: only the shaping
/// keys); returns clip (a trim beyond the actuators is clipped, not refused).
inline bool read_reference(Section& s, sim::Scenario& sc, bool mission) {
  if (mission) {
    for (const char* key : {"glide_angle", "speed", "clip"})
      if (s.has(key))
        s.fail(key,
               "with [mission] the legs are the references ([reference] holds only the shaping "
               "keys)");
  } else {
    sc.reference = read_glide(s, sc.model);
  }
  read_shaping(s, sc);
  return !mission && s.flag("clip", false);
}

}  // namespace aug::apps::scenario

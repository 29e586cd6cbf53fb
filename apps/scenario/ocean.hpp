// SPDX-License-Identifier: MIT
#pragma once
// [ocean]: the water's density in depth and time, the hull's volume, the vertical water velocity,
// the horizontal current and the surface waves (docs/scenarios.md); absent: still water of density
// rho, the plant exactly as without it.

#include <string>

#include "../toml_section.hpp"
#include "aug/scenario/scenario.hpp"
#include "keys.hpp"
#include "sensors.hpp"

namespace aug::apps::scenario {

/// phase_deg [deg] or seed (a phase drawn from the seed), not both.
inline void read_phase(Section& s, double& phase) {
  if (s.has("phase_deg") && s.has("seed")) s.fail("seed", "give phase_deg or seed, not both");
  phase = s.number("phase_deg", 0) * kDeg;
  if (s.has("seed")) phase = sim::seeded_phase(read_seed(s, "seed", 0));
}

/// [[<path>]] points of depth and one value: each point's keys checked.
template <class Point, class ReadPoint>
void read_points(const toml::array& points, const std::string& path, const std::string& file,
                 std::vector<Point>& out, ReadPoint read_point) {
  int i = 0;
  for (const auto& node : points) {
    Section p(*node.as_table(), path + "[" + std::to_string(i++) + "]", file);
    Point pt;
    read_point(p, pt);
    p.done();
    out.push_back(pt);
  }
}

/// The density: constant, a thermocline or a table of [[ocean.density]] points.
inline void read_density(Section& o, sim::Ocean& ocean, const std::string& file) {
  o.read(row_of_key(kOceanKeys, "rho"), ocean);
  ocean.rho_surface = ocean.rho_ref;
  ocean.profile = o.choice("profile", sim::DensityProfile::constant);
  const bool thermocline = ocean.profile == sim::DensityProfile::thermocline;
  static const char* const thermocline_keys[] = {"rho_surface", "d_rho", "z_c", "width"};
  if (thermocline || o.has("d_temperature"))
    for (const char* key : thermocline_keys)
      o.read(row_of_key(kOceanKeys, key), ocean);
  for (const char* key : thermocline_keys)
    if (!thermocline && o.has(key) && !o.has("d_temperature"))
      o.fail(key, "only with profile = \"thermocline\" (or d_temperature)");
  if (const toml::array* points = o.array_of_tables("density")) {
    if (ocean.profile != sim::DensityProfile::table)
      o.fail("density", "[[ocean.density]] points need profile = \"table\"");
    read_points(*points, "ocean.density", file, ocean.table, [](Section& p, sim::DensityPoint& pt) {
      pt.depth = p.number("depth", 0, true);
      pt.rho = p.positive("rho", 0, true);
    });
  }
  for (const char* key : {"change_rho", "change_start", "change_duration", "compressibility",
                          "thermal_expansion", "d_temperature"})
    o.read(row_of_key(kOceanKeys, key), ocean);
}

/// [ocean.current]: u (uniform) or [[ocean.current.profile]] points.
inline void read_current(Section c, sim::Ocean& ocean, const std::string& file) {
  auto& cur = ocean.current;
  const toml::array* points = c.array_of_tables("profile");
  if (points && c.has("u")) c.fail("u", "give u (uniform) or [[ocean.current.profile]], not both");
  if (!points && !c.has("u")) c.fail("u", "missing (or give [[ocean.current.profile]] points)");
  c.read(row_of_key(kCurrentKeys, "u"), cur);
  if (points) {
    read_points(*points, "ocean.current.profile", file, cur.table,
                [&](Section& p, sim::CurrentPoint& pt) {
                  pt.depth = p.number("depth", 0, true);
                  pt.u = p.number("u", 0, true);
                  if (!cur.table.empty() && !(pt.depth > cur.table.back().depth))
                    p.fail("depth", "must increase down the profile");
                });
    if (cur.table.size() < 2) c.fail("profile", "a profile needs at least 2 points");
  }
  if (const Status st = ocean.validate(); !st && row_of_field(kCurrentKeys, st.error().field))
    c.fail(st.error(), kCurrentKeys);
  c.done();
}

/// [ocean.waves]: surface-wave orbital velocity.
inline void read_waves(Section w, sim::Ocean& ocean) {
  w.read_all(kWaveKeys, ocean.waves);
  read_phase(w, ocean.waves.phase);
  if (const Status st = ocean.validate(); !st && row_of_field(kWaveKeys, st.error().field))
    w.fail(st.error(), kWaveKeys);
  w.done();
}

inline void read_ocean(Section o, sim::Ocean& ocean, const std::string& file) {
  read_density(o, ocean, file);
  if (o.has("vertical_velocity")) {
    auto v = o.section("vertical_velocity");
    v.read_all(kVerticalVelocityKeys, ocean.vertical);
    read_phase(v, ocean.vertical.phase);
    v.done();
  }
  if (o.has("current")) read_current(o.section("current"), ocean, file);
  if (o.has("waves")) read_waves(o.section("waves"), ocean);
  if (const Status st = ocean.validate(); !st) {
    if (row_of_field(kVerticalVelocityKeys, st.error().field))
      o.section("vertical_velocity").fail(st.error(), kVerticalVelocityKeys);
    o.fail(st.error(), kOceanKeys);
  }
  o.done();
}

}  // namespace aug::apps::scenario

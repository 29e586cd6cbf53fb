// SPDX-License-Identifier: MIT
#pragma once
// [sensors] (seed, estimator, one table per measured quantity) and [disturbance] (the paper's
// matched disturbance and the pitch moment).

#include <cmath>
#include <cstdint>

#include "../toml_section.hpp"
#include "aug/scenario/scenario.hpp"
#include "keys.hpp"

namespace aug::apps::scenario {

/// A seed: a whole number >= 0 that a double holds exactly.
inline std::uint64_t read_seed(Section& s, const char* key, double fallback) {
  const double seed = s.number(key, fallback);
  if (!(seed >= 0 && seed <= 9007199254740992.0 && seed == std::floor(seed)))
    s.fail(key, "must be a whole number >= 0");
  return static_cast<std::uint64_t>(seed);
}

/// [sensors]: seed, estimator, and one table per measured quantity (docs/scenarios.md).
inline void read_sensors(Section ss, sim::Scenario& sc) {
  auto& set = sc.loop.sensors;
  set.seed = read_seed(ss, "seed", 1);
  sc.estimator = ss.choice("estimator", sim::Estimator::none);
  for (int i : sim::SensorSet::quantities) {
    const char* name = state::name(i);
    if (!ss.has(name)) continue;
    auto q = ss.section(name);
    sim::SensorModel& m = set.by_state[std::size_t(i)];
    m.present = true;
    q.read_all(kSensorKeys, m);
    const double delay = q.number("delay", 0);
    if (!(delay >= 0 && delay <= sim::SensorModel::max_delay && delay == std::floor(delay)))
      q.fail("delay", "must be a whole number of samples, 0..64");
    m.delay = int(delay);
    if (const Status st = m.validate(); !st) q.fail(st.error(), kSensorKeys);
    q.done();
  }
  ss.done();
}

/// [disturbance]: a1, a2, omega; the pitch moment's moment_step, moment_step_time,
/// moment_amplitude, moment_period.
inline void read_disturbance(Section d, sim::Disturbance& dist) {
  d.read_all(kDisturbanceKeys, dist);
  d.done();
}

}  // namespace aug::apps::scenario

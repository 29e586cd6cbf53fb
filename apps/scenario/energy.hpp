// SPDX-License-Identifier: MIT
#pragma once
// [energy]: the consumers' parameters (docs/scenarios.md; defaults: typical values).

#include "../toml_section.hpp"
#include "aug/scenario/scenario.hpp"
#include "keys.hpp"

namespace aug::apps::scenario {

inline void read_energy(Section s, sim::EnergyModel& e) {
  for (const auto& k : kEnergyKeys)
    if (k.of)
      s.read(k, e);
    else
      e.regeneration = s.flag(k.key, e.regeneration);
  if (const Status st = e.validate(); !st) s.fail(st.error(), kEnergyKeys);
  s.done();
}

}  // namespace aug::apps::scenario

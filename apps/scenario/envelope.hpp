// SPDX-License-Identifier: MIT
#pragma once
// [envelope]: the flight envelope a run must stay inside (aug/world/envelope.hpp).

#include "../toml_section.hpp"
#include "aug/scenario/scenario.hpp"
#include "keys.hpp"

namespace aug::apps::scenario {

inline void read_envelope(Section e, sim::EnvelopeLimits& limits) {
  e.read_all(kEnvelopeKeys, limits);
  e.done();
}

}  // namespace aug::apps::scenario

// SPDX-License-Identifier: MIT
#include "run_scenario.hpp"

#include "aug/scenario/run.hpp"

namespace aug::apps {

sim::RunOutcome run_scenario(const sim::Scenario& sc, const std::string& name,
                             const Recorder& record) {
  return value_or_throw(sim::run(sc, name, record));
}

}  // namespace aug::apps

// SPDX-License-Identifier: MIT
#include "run_scenario.hpp"

namespace aug::apps {

sim::RunOutcome run_scenario(const sim::Scenario& sc, const std::string& name,
                             const Recorder& record) {
  return sim::run(sc, name, record);
}

}  // namespace aug::apps

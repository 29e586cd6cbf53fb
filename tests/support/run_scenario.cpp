// SPDX-License-Identifier: MIT
#include "run_scenario.hpp"

namespace aug::test {

sim::RunOutcome run_scenario(const sim::Scenario& sc, const std::string& name,
                             const std::function<void(const sim::TraceRow&)>& record) {
  return sim::run(sc, name, record);
}

}  // namespace aug::test

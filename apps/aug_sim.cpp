// SPDX-License-Identifier: MIT
// aug_sim: closed-loop simulation of the glider scenarios, writing one CSV trace per
// (scenario, controller) and a metrics table. See docs/aug_sim.md.
#include "glider_app.hpp"
#include "sim_main.hpp"

// The plants aug_sim flies (docs/development.md "Adding a plant").
int main(int argc, char** argv) {
  return aug::apps::sim_main<aug::apps::GliderApp>(argc, argv);
}

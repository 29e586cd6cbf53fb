// SPDX-License-Identifier: MIT
// aug_sim with a second plant registered: the glider and the pendulum of
// tests/apps/pendulum_app.hpp (docs/development.md "Adding a plant"). Its tests are in
// tests/apps/CMakeLists.txt.
#include "glider_app.hpp"
#include "pendulum_app.hpp"
#include "sim_main.hpp"

int main(int c, char** v) {
  return aug::apps::sim_main<aug::apps::GliderApp, pendulum::App>(c, v);
}

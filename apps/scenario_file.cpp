// SPDX-License-Identifier: MIT
// The scenario reader (apps/scenario_file.hpp), compiled once.
#include "scenario_file.hpp"

#include <toml++/toml.h>

#include <string>

#include "scenario/actuators.hpp"
#include "scenario/controllers.hpp"
#include "scenario/energy.hpp"
#include "scenario/envelope.hpp"
#include "scenario/guidance.hpp"
#include "scenario/initial.hpp"
#include "scenario/keys.hpp"
#include "scenario/loop.hpp"
#include "scenario/mission.hpp"
#include "scenario/ocean.hpp"
#include "scenario/plant.hpp"
#include "scenario/sensors.hpp"
#include "scenario_input.hpp"

namespace aug::apps {

// The order of the sections is the order their checks need (and so which of two errors is
// reported).
sim::Scenario read_scenario_file(const std::filesystem::path& path) {
  using namespace scenario;
  const std::string file = path.string();
  toml::table root = parse_scenario_toml(file);
  Section top(root, "", file);
  sim::Scenario sc;
  sc.name = path.stem().string();
  read_loop(top, sc);
  {
    auto p = top.section("plant");
    read_parameters(p, sc.plant);
    sc.model = sc.plant;  // [model]: what it does not say is the plant's
    auto m = top.section("model");
    read_parameters(m, sc.model);
  }
  // The run starts in the plant's trim; the references are the model's (docs/scenarios.md).
  auto initial = top.section("initial");
  auto reference = top.section("reference");
  read_initial(initial, sc);
  const bool mission = top.has("mission");  // its legs are the references
  const bool clip = read_reference(reference, sc, mission);
  read_sensors(top.section("sensors"), sc);
  read_disturbance(top.section("disturbance"), sc.loop.disturbance);
  read_ocean(top.section("ocean"), sc.loop.ocean, file);
  sc.loop.ocean.waves.g = sc.plant.g;  // the waves' dispersion relation
  read_events(top, sc.plant, sc.loop.events, file);
  read_envelope(top.section("envelope"), sc.loop.envelope);
  const Actuators act = read_actuators(top.section("actuators"), sc.loop.actuators, file);
  // The EKF predicts with the controller's commands [w1, u_b]; servo drives fly their own
  // (measured on slocum_manoeuvre at the 4 s cycle with datasheet noise: 1.3-1.4 deg off,
  // saturated).
  if (sc.estimator == sim::Estimator::ekf && act.servo)
    top.section("sensors").fail("estimator",
                                "\"ekf\" cannot fly with servo drives ([actuators] model = "
                                "\"servo\"): it predicts with the controller's w1 and u_b, which "
                                "the drives do not apply");
  bool initial_clipped = false;
  check_reachable(initial, sc.plant, sc.initial, act, false, initial_clipped);
  if (!mission) check_reachable(reference, sc.model, sc.reference, act, clip, sc.reference_clipped);
  if (!(sc.initial_depth < sc.loop.envelope.sea_floor))
    initial.fail("depth", "must be above the sea floor (envelope.sea_floor)");
  if (mission) read_mission(top.section("mission"), sc, act);
  read_energy(top.section("energy"), sc.energy);
  initial.done();
  reference.done();
  sc.structure = top.choice("structure", sim::Structure::cascade);
  read_stall(top.section("stall"), sc);
  if (top.has("guidance")) read_guidance(top.section("guidance"), sc, act);
  read_cvode(top.section("cvode"), sc.cvode);
  read_controllers(top, root, sc, act, file);
  check_loop(top, sc, act);
  // aug_mc's and aug_tune's sections (apps/uncertainty.hpp, docs/monte_carlo.md): a file that
  // has them runs here as its nominal scenario.
  for (const char* k : {"uncertainty", "success", "tune"})
    (void)top.table(k);
  top.done();
  return sc;
}

}  // namespace aug::apps

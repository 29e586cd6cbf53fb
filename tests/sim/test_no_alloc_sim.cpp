// SPDX-License-Identifier: MIT
// No heap allocation inside the simulation loop (sim::simulate), for sampled RK4, continuous RK4
// and sampled CVODE runs. Its own executable: it replaces the global operator new/delete with
// counting versions and, on glibc without AddressSanitizer, also malloc/calloc/realloc (SUNDIALS
// is C and allocates with malloc, which a counting operator new never sees). Everything a run
// needs (scenario, controller, trace vector, CVODE stepper) is set up before counting starts;
// only the closed loop inside sim::run is counted (flown through apps::run_scenario, as aug_sim
// flies it: a std::function call per row, which allocates nothing).
#include <catch2/catch.hpp>

#include <cstddef>
#include <vector>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/control/paper_gains.hpp"
#include "aug/model/trim.hpp"
#include "aug/world/glider_plant.hpp"

#include "../support/allocation_counter.hpp"
#include "run_scenario.hpp"

const bool kCountsMalloc = aug::test::counts_malloc();

namespace {

using aug::sim::Integrator;
using aug::sim::Mode;
using aug::sim::RunResult;
using aug::sim::RunStatus;
using aug::sim::TraceRow;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

using aug::test::Allocations;
using aug::test::counting;

/// The shipped scenarios in one (data/scenarios/*.toml built in code): nominal manoeuvre, the
/// disturbance scenario's delta1/delta2 and actuators, the parameter-variation event, so every
/// branch of the loop (events, disturbance, limits) runs. 20 s: past the pitch settling (~9 s).
aug::sim::Scenario make_scenario(Mode mode, Integrator integrator) {
  aug::sim::Scenario sc;
  sc.name = "no_alloc";
  sc.initial = {-25 * kDeg, 0.3};
  sc.initial_depth = 20;  // submerged for the whole run
  sc.reference = {25 * kDeg, 0.3};
  sc.loop.duration = 20;
  sc.loop.sample_time = 1e-3;
  sc.loop.mode = mode;
  sc.loop.disturbance.a1 = 5.0;
  sc.loop.disturbance.a2 = 0.1;
  sc.loop.events.push_back({10.0, 1.3});
  sc.loop.envelope.alpha_max = 20 * kDeg;
  sc.integrator = integrator;
  aug::sim::CascadeSpec c;
  c.name = "stw";
  c.params = aug::control::designed_cascade<double>(aug::control::Algorithm::stw);
  c.params.buoyancy.u_b_max = 0.2;  // the disturbance scenario's pump
  sc.cascades.push_back(c);
  return sc;
}

struct Run {
  RunResult result;
  Allocations allocations;
  std::size_t rows = 0;
};

/// Flies the scenario through sim::run and counts the allocations of the closed loop itself:
/// from the first recorded sample to the last (set-up before and metrics after are not counted;
/// the recorder only snapshots the counter).
Run run_counted(const aug::sim::Scenario& sc) {
  REQUIRE(sc.loop.validate().ok());
  Run run;
  Allocations first{}, last{};
  aug::test::start_counting();
  const auto out = aug::apps::run_scenario(sc, sc.controller_names().front(), [&](const TraceRow&) {
    (run.rows == 0 ? first : last) = aug::test::current_count();
    ++run.rows;
  });
  aug::test::stop_counting();
  run.result = out.result;
  run.allocations.new_calls = last.new_calls - first.new_calls;
  run.allocations.malloc_calls = last.malloc_calls - first.malloc_calls;
  return run;
}

Run run_cascade(Mode mode, Integrator integrator) {
  return run_counted(make_scenario(mode, integrator));
}

void report(const char* what, const Run& r) {
  WARN(what << ": " << r.result.samples << " samples, operator new calls "
            << r.allocations.new_calls << ", malloc/calloc/realloc calls "
            << (kCountsMalloc ? std::to_string(r.allocations.malloc_calls)
                              : std::string("not counted (AddressSanitizer build)")));
}

}  // namespace

TEST_CASE("the counting allocator sees what it must", "[sim][no_alloc]") {
  const Allocations a = counting([] {
    auto* v = new std::vector<double>(100);
    // Both pointers stored, so that clang may not elide the allocations.
    std::vector<double>* volatile escaped = v;
    double* volatile buffer = v->data();
    (void)escaped;
    (void)buffer;
    delete v;
  });
  CHECK(a.new_calls == 2);  // the vector object and its buffer
  if (kCountsMalloc) {
    CHECK(a.malloc_calls >= 2);
    const Allocations m = counting([] {
      void* volatile p = std::malloc(64);
      std::free(p);
    });
    CHECK(m.new_calls == 0);
    CHECK(m.malloc_calls == 1);
  }
}

TEST_CASE("sampled RK4: no heap allocation inside sim::simulate", "[sim][no_alloc]") {
  const Run r = run_cascade(Mode::sampled, Integrator::rk4);
  report("sampled RK4 (cascade STW)", r);
  REQUIRE(r.result.status == RunStatus::ok);
  REQUIRE(r.rows == 20001);
  CHECK(r.allocations.new_calls == 0);
  CHECK(r.allocations.malloc_calls == 0);
}

TEST_CASE("sampled RK4, a mission of yos: no heap allocation inside the loop", "[sim][no_alloc]") {
  // A narrow band (20..23 m) so that the 300 s hold several inflections; the yo log reserves its
  // rows before the first sample, the energy bill and the leg logic allocate nothing.
  aug::sim::Scenario sc = make_scenario(Mode::sampled, Integrator::rk4);
  sc.loop.disturbance = {};
  sc.loop.events.clear();
  sc.loop.duration = 300;
  sc.initial_depth = 21;
  auto& m = sc.mission;
  m.active = true;
  m.dive_glide_angle = -25 * kDeg;
  m.climb_glide_angle = 25 * kDeg;
  m.z_dive = 23;
  m.z_climb = 20;
  m.yos = 100;
  sc.reference = {m.dive_glide_angle, m.dive_speed};
  const Run r = run_counted(sc);
  report("sampled RK4 mission (cascade STW)", r);
  REQUIRE(r.result.status == RunStatus::ok);
  REQUIRE(r.rows == 300001);
  CHECK(r.allocations.new_calls == 0);
  CHECK(r.allocations.malloc_calls == 0);
}

TEST_CASE("continuous RK4: no heap allocation inside sim::simulate", "[sim][no_alloc]") {
  const Run r = run_cascade(Mode::continuous, Integrator::rk4);
  report("continuous RK4 (cascade STW)", r);
  REQUIRE(r.result.status == RunStatus::ok);
  REQUIRE(r.rows == 20001);
  CHECK(r.allocations.new_calls == 0);
  CHECK(r.allocations.malloc_calls == 0);
}

TEST_CASE("sampled RK4 with noisy, delayed sensors and the EKF in the loop: no heap allocation",
          "[sim][no_alloc][estimation]") {
  auto sc = make_scenario(Mode::sampled, Integrator::rk4);
  sc.estimator = aug::sim::Estimator::ekf;
  sc.loop.sensors.seed = 7;
  for (int i : {aug::state::theta, aug::state::omega2, aug::state::z, aug::state::r_p1}) {
    auto& m = sc.loop.sensors.by_state[std::size_t(i)];
    m.present = true;
    m.sigma = 1e-3;
    m.quantum = 1e-4;
    m.delay = 2;
  }
  const Run r = run_counted(sc);
  report("sampled RK4 (cascade STW on the EKF, noisy sensors)", r);
  REQUIRE(r.result.status == RunStatus::ok);
  REQUIRE(r.rows == 20001);
  CHECK(r.allocations.new_calls == 0);
  CHECK(r.allocations.malloc_calls == 0);
}

TEST_CASE("sampled RK4, paper single loop up to its envelope exit: no heap allocation",
          "[sim][no_alloc]") {
  // the envelope-exit path (status text written with snprintf) runs inside the counted call
  auto sc = make_scenario(Mode::sampled, Integrator::rk4);
  sc.structure = aug::sim::Structure::paper;
  sc.single_loops.push_back(
      {"vgstw", aug::control::table3_single_loop<double>(aug::control::PaperScenario::nominal,
                                                         aug::control::Algorithm::generalized)});
  const Run r = run_counted(sc);
  report("sampled RK4 (paper single loop, to the envelope exit)", r);
  REQUIRE(r.result.status == RunStatus::envelope);
  CHECK(r.allocations.new_calls == 0);
  CHECK(r.allocations.malloc_calls == 0);
}

// CVODE (SUNDIALS 6.4, Debian 12): no operator new, and no malloc per sample interval: the
// stepper's own difference Jacobian (CVodeSetJacFn) replaced SUNDIALS' cvLsDenseDQJac, which
// cloned an N_Vector (3 mallocs) at every restart. What is left is a few mallocs once, in the
// stepper's first integrate(); the count must not grow with the number of samples.
namespace {
constexpr long kCvodeMallocsFirstCall = 5;

void check_cvode(aug::sim::CvodeIteration iteration, const char* what) {
  auto sc = make_scenario(Mode::sampled, Integrator::cvode);
  sc.cvode.iteration = iteration;
  const Run r = run_counted(sc);
  report(what, r);
  REQUIRE(r.result.status == RunStatus::ok);
  REQUIRE(r.rows == 20001);
  CHECK(r.allocations.new_calls == 0);
  CHECK(r.allocations.malloc_calls <= kCvodeMallocsFirstCall);
}
}  // namespace

TEST_CASE("sampled CVODE (BDF, Newton): no heap allocation per sample inside sim::simulate",
          "[sim][no_alloc][cvode]") {
  check_cvode(aug::sim::CvodeIteration::newton, "sampled CVODE newton (cascade STW)");
}

TEST_CASE("sampled CVODE (fixed-point iteration): no heap allocation per sample",
          "[sim][no_alloc][cvode]") {
  check_cvode(aug::sim::CvodeIteration::fixed_point, "sampled CVODE fixed point (cascade STW)");
}

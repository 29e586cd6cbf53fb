// No heap allocation inside the simulation loop (sim::simulate), for sampled RK4, continuous RK4
// and sampled CVODE runs. Its own executable: it replaces the global operator new/delete with
// counting versions and, on glibc without AddressSanitizer, also malloc/calloc/realloc (SUNDIALS
// is C and allocates with malloc, which a counting operator new never sees). Everything a run
// needs (scenario, controller, trace vector, CVODE stepper) is set up before counting starts;
// only the sim::simulate call is counted.
#include <catch2/catch.hpp>

#include <cstddef>
#include <vector>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/paper_gains.hpp"
#include "aug/model/trim.hpp"
#include "aug/sim/closed_loop.hpp"
#include "aug/sim/cvode_plant_integrator.hpp"
#include "aug/sim/scenario.hpp"

#include "../support/allocation_counter.hpp"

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
  auto& p = c.params;
  p.c1 = 0.8;
  p.c_r = 10;
  p.filter.omega_f = 4;
  p.filter.rate_max = 0.05;
  p.r_p1_max = 0.09;
  p.w1_max = 4;
  p.nominal = sc.plant;
  p.outer.stw.k1 = 1;
  p.outer.stw.k2 = 0.05;
  p.inner.stw.k1 = 4;
  p.inner.stw.k2 = 8;
  p.buoyancy.algorithm.stw.k1 = 0.85;
  p.buoyancy.algorithm.stw.k2 = 0.35;
  p.buoyancy.u_b_max = 0.2;
  p.buoyancy.m_b_min = 0;
  p.buoyancy.m_b_max = 2;
  sc.cascades.push_back(c);
  return sc;
}

struct Run {
  RunResult result;
  Allocations allocations;
  std::size_t rows = 0;
};

/// Sets up everything, then counts during sim::simulate only.
template <class Loop>
Run run_counted(const aug::sim::Scenario& sc, Loop loop) {
  REQUIRE(sc.loop.validate().ok());
  const auto x0 = aug::compute_trim(sc.plant, sc.initial.glide_angle, sc.initial.speed).value();
  const auto xr = aug::compute_trim(sc.plant, sc.reference.glide_angle, sc.reference.speed).value();
  aug::control::GliderReference<double> ref;
  ref.pitch.theta_d = xr.theta;
  ref.buoyancy.m_b_d = xr.m_b;
  std::vector<TraceRow> rows;
  rows.reserve(std::size_t(sc.loop.duration / sc.loop.sample_time) + 2);
  const auto record = [&rows](const TraceRow& r) { rows.push_back(r); };
  Run run;
  if (sc.integrator == Integrator::cvode) {
    aug::sim::CvodePlantIntegrator cvode(sc.cvode);  // allocates: before counting
    REQUIRE(cvode.status().ok());
    run.allocations = counting([&] {
      run.result = aug::sim::simulate(sc.plant, loop, x0.state(), ref, sc.loop, cvode, record);
    });
  } else {
    const aug::sim::Rk4PlantIntegrator rk4{sc.loop.rk4_substeps};
    run.allocations = counting([&] {
      run.result = aug::sim::simulate(sc.plant, loop, x0.state(), ref, sc.loop, rk4, record);
    });
  }
  run.rows = rows.size();
  return run;
}

Run run_cascade(Mode mode, Integrator integrator) {
  const auto sc = make_scenario(mode, integrator);
  return run_counted(
      sc, aug::control::CascadeController<double>::create(sc.cascades[0].params).value());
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

TEST_CASE("continuous RK4: no heap allocation inside sim::simulate", "[sim][no_alloc]") {
  const Run r = run_cascade(Mode::continuous, Integrator::rk4);
  report("continuous RK4 (cascade STW)", r);
  REQUIRE(r.result.status == RunStatus::ok);
  REQUIRE(r.rows == 20001);
  CHECK(r.allocations.new_calls == 0);
  CHECK(r.allocations.malloc_calls == 0);
}

TEST_CASE("sampled RK4, paper single loop up to its envelope exit: no heap allocation",
          "[sim][no_alloc]") {
  // the envelope-exit path (status text written with snprintf) runs inside the counted call
  const auto sc = make_scenario(Mode::sampled, Integrator::rk4);
  const auto g = aug::control::table3<double>(aug::control::PaperScenario::nominal);
  aug::control::SingleLoopParams<double> p;
  p.pitch.c1 = g.c1;
  p.pitch.nominal = sc.plant;
  p.pitch.algorithm = aug::control::vgstw_gains(g.gamma11, g.gamma12, g.gamma13);
  p.buoyancy.algorithm = aug::control::vgstw_gains(g.gamma21, g.gamma22, g.gamma23);
  const Run r = run_counted(sc, aug::control::SingleLoopController<double>::create(p).value());
  report("sampled RK4 (paper single loop, to the envelope exit)", r);
  REQUIRE(r.result.status == RunStatus::envelope);
  CHECK(r.allocations.new_calls == 0);
  CHECK(r.allocations.malloc_calls == 0);
}

// CVODE measured (SUNDIALS 6.4, Debian 12): no operator new, but 3 malloc calls per sample
// interval (each freed again within it), plus a few once, in the stepper's first integrate():
// SUNDIALS' difference-quotient dense Jacobian (cvLsDenseDQJac clones an empty N_Vector: vector,
// ops table, content), evaluated once per interval because every sample restarts CVODE. A user
// Jacobian (CVodeSetJacFn) would remove them; the test holds the count at that bound (no growth,
// nothing per internal step). (The flag-name malloc on success is gone: cvode_stepper.hpp.)
constexpr long kCvodeMallocsPerInterval = 3;
constexpr long kCvodeMallocsFirstCall = 5;

TEST_CASE("sampled CVODE: no operator new, a bounded malloc count inside sim::simulate",
          "[sim][no_alloc][cvode]") {
  const Run r = run_cascade(Mode::sampled, Integrator::cvode);
  report("sampled CVODE (cascade STW)", r);
  REQUIRE(r.result.status == RunStatus::ok);
  REQUIRE(r.rows == 20001);
  CHECK(r.allocations.new_calls == 0);
  const long intervals = r.result.samples - 1;
  CHECK(r.allocations.malloc_calls <=
        kCvodeMallocsPerInterval * intervals + kCvodeMallocsFirstCall);
}

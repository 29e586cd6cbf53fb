// SPDX-License-Identifier: MIT
// Micro-benchmarks of the library's inner loops, in double and float: the plant derivative, one
// controller update (both channels) per structure and algorithm, one RK4 step of the plant.
// Every iteration takes the next state of a recorded nominal run (bench_common.hpp), so the
// branches taken are those of a simulation, not of one frozen state.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "aug/model/glider.hpp"
#include "aug/sim/rk4.hpp"
#include "bench_common.hpp"

namespace {

using aug::GliderInput;
using aug::GliderModel;
using aug::GliderState;

template <class S>
const char* scalar_name() {
  return sizeof(S) == sizeof(float) ? "float" : "double";
}

template <class S>
void plant_derivative(benchmark::State& st) {
  const auto xs = aug_bench::trajectory_as<S>();
  const GliderModel<S> plant{};
  const GliderInput<S> u(S(0.1), S(0.01));
  std::size_t i = 0;
  for (auto _ : st) {
    GliderState<S> dx = plant.derivative(S(0), xs[i], u);
    benchmark::DoNotOptimize(dx);
    i = (i + 1 == xs.size()) ? 0 : i + 1;
  }
  st.SetItemsProcessed(st.iterations());
}

// One RK4 step of the plant (4 derivative evaluations) with a held input, h = 1 ms.
template <class S>
void rk4_step(benchmark::State& st) {
  const auto xs = aug_bench::trajectory_as<S>();
  const GliderModel<S> plant{};
  const GliderInput<S> u(S(0.1), S(0.01));
  const aug::sim::Rk4<GliderState<S>> rk4;
  auto sys = [&](const GliderState<S>& x, GliderState<S>& dx, S t) {
    dx = plant.derivative(t, x, u);
  };
  std::size_t i = 0;
  for (auto _ : st) {
    GliderState<S> x = xs[i];
    rk4.do_step(sys, x, S(0), S(1e-3));
    benchmark::DoNotOptimize(x);
    i = (i + 1 == xs.size()) ? 0 : i + 1;
  }
  st.SetItemsProcessed(st.iterations());
}

// One sampled update of both channels (pitch and buoyancy), Ts = 1 ms. The controller is reset
// when the recorded trajectory wraps around, so its integrals stay those of a run.
template <class Loop, class Params>
void controller_update(benchmark::State& st, const Params& params) {
  using S = typename Loop::State::Scalar;
  const auto xs = aug_bench::trajectory_as<S>();
  const aug_bench::Manoeuvre<S> m;
  auto created = Loop::create(params);
  if (!created) {
    st.SkipWithError("controller parameters refused");
    return;
  }
  Loop loop = created.value();
  std::size_t i = 0;
  long held = 0;
  for (auto _ : st) {
    const auto cs = loop.update(xs[i], m.ref, S(1e-3));
    benchmark::DoNotOptimize(cs);
    held += cs.held ? 1 : 0;
    if (++i == xs.size()) {
      i = 0;
      loop.reset();
    }
  }
  st.SetItemsProcessed(st.iterations());
  st.counters["held"] = double(held);
}

template <class S>
void register_scalar() {
  const std::string s = scalar_name<S>();
  benchmark::RegisterBenchmark(("plant_derivative/" + s).c_str(), plant_derivative<S>);
  benchmark::RegisterBenchmark(("rk4_step/" + s).c_str(), rk4_step<S>);
  for (const bool vgstw : {false, true}) {
    const std::string alg = vgstw ? "vgstw" : "stw";
    benchmark::RegisterBenchmark(
        ("controller_update/single_loop/" + alg + "/" + s).c_str(),
        controller_update<aug::control::SingleLoopController<S>, aug::control::SingleLoopParams<S>>,
        aug_bench::single_loop_params<S>(vgstw));
    benchmark::RegisterBenchmark(
        ("controller_update/cascade/" + alg + "/" + s).c_str(),
        controller_update<aug::control::CascadeController<S>, aug::control::CascadeParams<S>>,
        aug_bench::cascade_params<S>(vgstw));
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_scalar<double>();
  register_scalar<float>();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

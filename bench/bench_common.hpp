// SPDX-License-Identifier: MIT
#pragma once
// Shared set-up of the benchmarks: the nominal scenario's controllers built in code (the values of
// data/scenarios/nominal.toml) and a recorded closed-loop trajectory to feed the kernels, so that
// every iteration sees a realistic state (branches of sign(), limits and saturations as in a run).

#include <cstddef>
#include <vector>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/control/paper_gains.hpp"
#include "aug/control/single_loop_controller.hpp"
#include "aug/model/trim.hpp"
#include "aug/world/glider_plant.hpp"

namespace aug_bench {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// [cascade.stw] / [cascade.vgstw] of nominal.toml with its [actuators]: the shipped preset.
template <class S>
aug::control::CascadeParams<S> cascade_params(bool vgstw) {
  using aug::control::Algorithm;
  return aug::control::designed_cascade<S>(vgstw ? Algorithm::generalized : Algorithm::stw);
}

/// [controllers.stw] / [controllers.vgstw] of nominal.toml: the paper's single loop, Table 3.
template <class S>
aug::control::SingleLoopParams<S> single_loop_params(bool vgstw) {
  using aug::control::Algorithm;
  return aug::control::table3_single_loop<S>(aug::control::PaperScenario::nominal,
                                             vgstw ? Algorithm::generalized : Algorithm::stw);
}

/// The nominal manoeuvre's start state and references (-25 deg dive to the +25 deg climb trim).
template <class S>
struct Manoeuvre {
  aug::GliderState<S> x0 = aug::GliderState<S>::Zero();
  aug::control::GliderReference<S> ref{};

  Manoeuvre() {
    const aug::GliderParameters<S> p{};
    x0 = aug::compute_trim(p, S(-25 * kDeg), S(0.3)).value().state();
    const auto xr = aug::compute_trim(p, S(25 * kDeg), S(0.3)).value();
    ref.pitch.theta_d = xr.theta;
    ref.buoyancy.m_b_d = xr.m_b;
  }
};

/// States of the nominal cascade (STW) run, every `stride` samples of Ts = 1 ms from t = 0:
/// the transient and the settled glide, as the kernels see them in a simulation.
inline std::vector<aug::GliderState<double>> nominal_trajectory(std::size_t count = 1024,
                                                                int stride = 20) {
  const Manoeuvre<double> m;
  auto loop =
      aug::control::CascadeController<double>::create(cascade_params<double>(false)).value();
  aug::sim::ClosedLoopOptions o;
  o.duration = 1e-3 * double(count) * stride;
  o.envelope.alpha_max = 20 * kDeg;
  std::vector<aug::GliderState<double>> states;
  states.reserve(count + 1);
  long k = 0;
  aug::sim::simulate(aug::GliderParameters<double>{}, loop, m.x0, m.ref, o,
                     aug::sim::Rk4PlantIntegrator{1}, [&](const aug::sim::TraceRow& r) {
                       if (k++ % stride == 0 && states.size() < count) states.push_back(r.x);
                     });
  return states;
}

template <class S>
std::vector<aug::GliderState<S>> trajectory_as() {
  static const std::vector<aug::GliderState<double>> states = nominal_trajectory();
  std::vector<aug::GliderState<S>> out;
  out.reserve(states.size());
  for (const auto& x : states)
    out.push_back(x.cast<S>());
  return out;
}

}  // namespace aug_bench

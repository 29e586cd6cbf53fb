// SPDX-License-Identifier: MIT
#pragma once
// The sampled loop's plant integrator backed by CVODE: one CVodeReInit per control sample, so
// CVODE only ever sees the smooth plant with a held input (never sign()).

#include <cstdio>

#include "aug/model/state.hpp"
#include "aug/sim/closed_loop.hpp"
#include "aug/sim/cvode_stepper.hpp"

namespace aug::sim {

/// For a plant of N states (default: the glider's).
template <int N = state::size>
class CvodePlantIntegrator {
 public:
  explicit CvodePlantIntegrator(const CvodeOptions& options) : stepper_(options) {}

  Status status() const noexcept { return stepper_.status(); }
  CvodeStats stats() const noexcept { return stepper_.stats(); }

  template <class System>
  AdvanceResult operator()(System& sys, Eigen::Matrix<double, N, 1>& x, double t0, double t1) {
    AdvanceResult r;
    const CvodeResult c = stepper_.integrate(sys, x, t0, t1);
    if (!c.ok()) {
      r.ok = false;
      std::snprintf(r.reason, sizeof r.reason, "cvode %s%s%s", c.flag_name,
                    c.message[0] ? ": " : "", c.message);
    }
    return r;
  }

 private:
  CvodeStepper<N> stepper_;
};

}  // namespace aug::sim

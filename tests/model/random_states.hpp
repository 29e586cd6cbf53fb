// SPDX-License-Identifier: MIT
#pragma once
// Reproducible random glider states inside the model's valid region, for property tests.
#include <random>

#include "aug/model/state.hpp"

namespace aug::test {

struct RandomStates {
  std::mt19937_64 rng{20210611u};
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  }

  GliderState<double> state() {
    GliderState<double> x;
    x[state::theta] = uniform(-0.8, 0.8);
    x[state::omega2] = uniform(-0.5, 0.5);
    x[state::v1] = uniform(0.05, 0.6);
    x[state::v3] = uniform(-0.1, 0.1);
    x[state::r_p1] = uniform(-0.2, 0.2);
    x[state::r_p1_dot] = uniform(-0.1, 0.1);
    x[state::m_b] = uniform(0.5, 1.5);
    x[state::x] = uniform(-10, 10);
    x[state::z] = uniform(0, 100);
    return x;
  }
};

}  // namespace aug::test

// SPDX-License-Identifier: MIT
#pragma once
// One RK4 step of the glider model with a held input: the control tests' plant (the project's
// stepper, aug/sim/rk4.hpp, on the model's derivative).

#include "aug/model/glider.hpp"
#include "aug/sim/rk4.hpp"

namespace aug::test {

template <class S>
GliderState<S> rk4_step(const GliderModel<S>& m, const GliderState<S>& x, const GliderInput<S>& u,
                        S dt) {
  GliderState<S> next = x;
  const auto sys = [&](const GliderState<S>& xs, GliderState<S>& dx, S t) {
    dx = m.derivative(t, xs, u);
  };
  sim::Rk4<GliderState<S>>{}.do_step(sys, next, S(0), dt);
  return next;
}

}  // namespace aug::test

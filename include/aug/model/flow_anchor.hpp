// SPDX-License-Identifier: MIT
#pragma once
// The flow (GliderModel::flow: sin/cos(theta), alpha, V) of a sequence of nearby states, e.g. the
// samples of a flight and their RK4 stages, with libm only now and then: while a state is near
// the anchor, the last state whose flow libm computed, its flow follows from the anchor's by
// GliderModel::flow_near (within 3 ulp of libm's); a state farther away is computed with libm
// and becomes the anchor. Every result is one step from a libm value, so nothing accumulates.
// At |omega2| = 0.1 rad/s (a pitch manoeuvre) an anchor lasts ~10 samples of 1 ms; in a steady
// glide far longer (a 200 s dive of bench/mission_6h.toml called atan2 5 times in 200,000 samples).
// Still water only (the flow through moving water depends on the water at the state).

#include "aug/model/glider.hpp"

namespace aug {

template <class Scalar>
class FlowAnchor {
 public:
  /// GliderModel::flow(x) in still water, to within 3 ulp.
  Flow<Scalar> flow(const GliderState<Scalar>& x) noexcept {
    Flow<Scalar> f;
    if (valid_ && GliderModel<Scalar>::flow_near(theta0_, f0_, x, f)) return f;
    f0_ = GliderModel<Scalar>::flow(x);
    theta0_ = x[state::theta];
    valid_ = true;
    return f0_;
  }
  /// Forget the anchor (the next flow() is libm's).
  void reset() noexcept { valid_ = false; }

 private:
  Flow<Scalar> f0_{};
  Scalar theta0_{};
  bool valid_ = false;
};

}  // namespace aug

// SPDX-License-Identifier: MIT
#pragma once
// A control structure flying on an estimate: each sample the EKF (aug/estimation/glider_ekf.hpp)
// is corrected with what the sensors measured, the structure (e.g. the cascade) computes its
// commands from the estimated full state, and the EKF predicts to the next sample with those
// commands. What an autopilot without a Doppler log runs: v1, v3 come from the filter.
// No heap, no exceptions; float or double.

#include "aug/control/control_sample.hpp"
#include "aug/control/references.hpp"
#include "aug/estimation/glider_ekf.hpp"

namespace aug::estimation {

/// The commands and trace values of one sample, plus the state the control law used.
template <class Scalar>
struct EstimatedSample : control::ControlSample<Scalar> {
  GliderState<Scalar> x_used = GliderState<Scalar>::Zero();
};

template <class Loop, class Scalar = double>
class EstimatedController {
 public:
  using State = GliderState<Scalar>;

  /// `measured[i]`: measurement quantity i (measurement::Index) is read from the sensors'
  /// state vector each sample; the others come from the filter.
  EstimatedController(const GliderEkf<Scalar>& ekf, const Loop& loop,
                      const bool (&measured)[measurement::size]) noexcept
      : ekf_(ekf), loop_(loop) {
    for (int i = 0; i < measurement::size; ++i)
      measured_[i] = measured[i];
  }

  /// `y`: the sensors' readings in a state vector (only the measured entries are used).
  [[nodiscard]] EstimatedSample<Scalar> update(
      const State& y, const control::GliderReference<Scalar>& ref, Scalar dt,
      const control::KnownDisturbance<Scalar>& d = {}) noexcept {
    GliderMeasurement<Scalar> m;
    for (int i = 0; i < measurement::size; ++i)
      if (measured_[i]) m.set(measurement::Index(i), y[kGliderIndex[i]]);
    const bool corrected = ekf_.correct(m);  // a refused reading leaves the estimate as it was
    EstimatedSample<Scalar> out;
    static_cast<control::ControlSample<Scalar>&>(out) = loop_.update(ekf_.state(), ref, dt, d);
    out.x_used = ekf_.state();
    const bool predicted = ekf_.predict(out.u, dt);
    out.fault = out.fault || !corrected || !predicted || ekf_.fault();
    return out;
  }

  const GliderEkf<Scalar>& filter() const noexcept { return ekf_; }
  const Loop& loop() const noexcept { return loop_; }

 private:
  // The GliderState index of each measurement quantity.
  static constexpr int kGliderIndex[measurement::size] = {state::theta, state::omega2,   state::z,
                                                          state::r_p1,  state::r_p1_dot, state::m_b,
                                                          state::v1,    state::v3};

  GliderEkf<Scalar> ekf_;
  Loop loop_;
  bool measured_[measurement::size] = {};
};

}  // namespace aug::estimation

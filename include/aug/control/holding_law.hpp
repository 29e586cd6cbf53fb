// SPDX-License-Identifier: MIT
#pragma once
// The holding law of the sampled pitch laws (docs/autopilot-rate.md, "Holding under noise"):
// once the reference has arrived, a low-gain LQI holds it. No fixed gain both settles a
// manoeuvre in a few cycles and ignores datasheet noise: the gain that moves the mass tens of
// millimetres for a degree of error also moves it for a tenth of a degree of noise at every
// sample. So the manoeuvre is flown with the design's gains and, with the reference still and
// the measured error within `band` for `samples` cycles, the law hands over to K_hold; it takes
// the manoeuvre gains back when the reference moves (faster than `still_rate`) or the error
// leaves `release` (a sudden moment), bumplessly both ways.
//
// K_hold comes from the declared noise: the LQI with the same Q and the input weight r raised
// in steps of 2 until the predicted noise response meets the targets. The prediction is exact
// for the linear sampled model: with u = -K (x + n) (n the measurement noise, the integral
// also integrating the pitch noise), x+ = Acl x + G n, and the discrete Lyapunov (Stein)
// equation P = Acl P Acl' + G Sigma G' gives the pitch error's variance P(0,0), the command's
// and that of its change per cycle (its travel).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "aug/control/lqi_pitch_controller.hpp"

namespace aug::control {

/// The measurement noise the design declares: standard deviations of the measured states.
struct PitchNoise {
  double theta = 0;     ///< [rad]
  double omega2 = 0;    ///< [rad/s]
  double v1 = 0;        ///< [m/s]
  double v3 = 0;        ///< [m/s]
  double r_p1 = 0;      ///< [m]
  double r_p1_dot = 0;  ///< [m/s]
  bool any() const noexcept {
    return theta > 0 || omega2 > 0 || v1 > 0 || v3 > 0 || r_p1 > 0 || r_p1_dot > 0;
  }
};

/// What the holding law must achieve under the declared noise (the outer law's share).
struct HoldingTargets {
  double pitch_error = 0.03 * 0.017453292519943295;  ///< mean |theta - theta_d| [rad]
  double command_travel = 0.020 / 60;                ///< mean travel of r_c [m/s]
  double entry_time = 2;  ///< the error within the band this long before the hand-over [s]
};

/// The hand-over and the holding gain (samples = 0: no holding law).
template <class Scalar>
struct HoldingParams {
  using Gain = Eigen::Matrix<Scalar, 1, kSampledPitchStates>;
  Gain K = Gain::Zero();  ///< holding gain, the layout of LqiPitchParams::K
  Scalar band{};          ///< hand over once |e| <= band for `samples` cycles [rad]
  Scalar release{};       ///< back to the manoeuvre gains when |e| > release [rad]
  /// The reference is still while |theta_d_dot| and its change per cycle over T stay within
  /// this [rad/s] (a shaped reference approaches its target asymptotically).
  Scalar still_rate{};
  int samples = 0;  ///< cycles within the band, reference still; 0: never hold

  bool active() const noexcept { return samples > 0; }
  Status validate() const noexcept {
    using aug::detail::is_finite;
    if (samples < 0) return Error{"hold.samples", "must be >= 0", double(samples)};
    if (!active()) return Ok{};
    for (int i = 0; i < kSampledPitchStates; ++i)
      if (!is_finite(K[i])) return Error{"hold.K", "gain must be finite", double(i)};
    if (!(K[kSampledPitchStates - 1] != Scalar(0)))
      return Error{"hold.K", "the holding law needs an integral gain", 0.0};
    if (!is_finite(band) || !(band > Scalar(0)))
      return Error{"hold.band", "must be > 0 and finite [rad]", double(band)};
    if (!is_finite(release) || !(release >= band))
      return Error{"hold.release", "must be finite and >= hold.band [rad]", double(release), true,
                   double(band)};
    if (!is_finite(still_rate) || !(still_rate >= Scalar(0)))
      return Error{"hold.still_rate", "must be >= 0 and finite [rad/s]", double(still_rate)};
    return Ok{};
  }
};

/// The predicted stationary response of a gain K to the declared noise.
struct NoiseResponse {
  double pitch_error = 0;     ///< mean |theta - theta_d| [rad]
  double command_std = 0;     ///< standard deviation of r_c [m]
  double command_travel = 0;  ///< mean |r_c[k] - r_c[k-1]| / T [m/s]
};

namespace detail {
template <int n>
NoiseResponse noise_response(const SampledPitchModel& m, const Eigen::Matrix<double, 1, n>& K,
                             const PitchNoise& noise) noexcept {
  using MatN = Eigen::Matrix<double, n, n>;
  const MatN Ad = m.Ad.template topLeftCorner<n, n>();
  const Eigen::Matrix<double, n, 1> Bd = m.Bd.template head<n>();
  const double s[6] = {noise.theta, noise.omega2, noise.v1, noise.v3, noise.r_p1, noise.r_p1_dot};
  // Noise on the n - 1 measured states; the integral integrates the pitch noise.
  Eigen::Matrix<double, n, n - 1> G = -Bd * K.template head<n - 1>();
  G(n - 1, 0) += m.T;
  Eigen::Matrix<double, n - 1, n - 1> Sigma = Eigen::Matrix<double, n - 1, n - 1>::Zero();
  for (int i = 0; i < n - 1; ++i)
    Sigma(i, i) = s[i] * s[i];
  // P = sum_k Acl^k W Acl'^k by doubling: 2^40 terms.
  MatN A = Ad - Bd * K, P = G * Sigma * G.transpose();
  for (int i = 0; i < 40; ++i) {
    P += A * P * A.transpose();
    A = A * A;
  }
  NoiseResponse r;
  const double pi = 3.14159265358979323846;
  r.pitch_error = std::sqrt(2 / pi) * std::sqrt(P(0, 0));
  // u[k] = -K x[k] - a n[k], a = K on the measured states; x[k] = Acl x[k-1] + G n[k-1], so
  //   u[k] - u[k-1] = -K (Acl - I) x[k-1] + (a - K G) n[k-1] - a n[k],  three independent terms.
  const Eigen::Matrix<double, 1, n - 1> a = K.template head<n - 1>();
  const Eigen::Matrix<double, 1, n> kd = K * (Ad - Bd * K - MatN::Identity());
  const Eigen::Matrix<double, 1, n - 1> b = a - K * G;
  const double var_u = (K * P * K.transpose())(0, 0) + (a * Sigma * a.transpose())(0, 0);
  const double var_du = (kd * P * kd.transpose())(0, 0) + (b * Sigma * b.transpose())(0, 0) +
                        (a * Sigma * a.transpose())(0, 0);
  r.command_std = std::sqrt(var_u);
  r.command_travel = std::sqrt(2 / pi) * std::sqrt(var_du) / m.T;  // E|N(0, var_du)| per T
  return r;
}
}  // namespace detail

/// The predicted noise response of the LQI gain K (7-state layout) on the design's model.
template <class Scalar>
NoiseResponse predict_noise_response(const LqiDesignResult<Scalar>& d,
                                     const PitchNoise& noise) noexcept {
  const Eigen::Matrix<double, 1, kSampledPitchStates> K = d.params.K.template cast<double>();
  if (d.model.n == 7) return detail::noise_response<7>(d.model, K, noise);
  Eigen::Matrix<double, 1, 5> K5;
  K5 << K.template head<4>(), K[kSampledPitchStates - 1];
  return detail::noise_response<5>(d.model, K5, noise);
}

template <class Scalar>
struct HoldingDesignResult {
  HoldingParams<Scalar> params{};
  double r = 0;             ///< the holding law's input weight [1/m^2]
  NoiseResponse manoeuvre;  ///< predicted for the manoeuvre gains
  NoiseResponse holding;    ///< predicted for K_hold
};

/// The holding law for the manoeuvre design `d` under `noise`. No noise, or manoeuvre gains that
/// already meet the targets: no holding law (samples = 0). The band is three standard deviations
/// of the measured error under the manoeuvre gains; release is three bands. Refuses targets that
/// are not positive and finite, and noise no input weight up to 1e12 r tames.
template <class Scalar>
Result<HoldingDesignResult<Scalar>> design_holding(const LqiDesign& d, const PitchNoise& noise,
                                                   const HoldingTargets& t = {}) noexcept {
  using aug::detail::is_finite;
  if (!is_finite(t.pitch_error) || !(t.pitch_error > 0))
    return Error{"hold.pitch_error", "must be > 0 and finite [rad]", t.pitch_error};
  if (!is_finite(t.command_travel) || !(t.command_travel > 0))
    return Error{"hold.command_travel", "must be > 0 and finite [m/s]", t.command_travel};
  if (!is_finite(t.entry_time) || !(t.entry_time >= 0))
    return Error{"hold.entry_time", "must be >= 0 and finite [s]", t.entry_time};
  const double s[6] = {noise.theta, noise.omega2, noise.v1, noise.v3, noise.r_p1, noise.r_p1_dot};
  for (double v : s)
    if (!is_finite(v) || v < 0) return Error{"noise", "sigma must be >= 0 and finite", v};
  HoldingDesignResult<Scalar> out;
  const Result<LqiDesignResult<double>> fast = design_lqi<double>(d);
  if (!fast) return fast.error();
  out.manoeuvre = predict_noise_response(fast.value(), noise);
  const auto meets = [&](const NoiseResponse& r) {
    return r.pitch_error <= t.pitch_error && r.command_travel <= t.command_travel;
  };
  if (!noise.any() || meets(out.manoeuvre)) return out;
  LqiDesign h = d;
  for (int k = 1; k <= 40; ++k) {
    h.r = d.r * std::pow(2.0, k);
    const Result<LqiDesignResult<double>> held = design_lqi<double>(h);
    if (!held) return held.error();
    out.holding = predict_noise_response(held.value(), noise);
    if (!meets(out.holding)) continue;
    out.r = h.r;
    HoldingParams<Scalar>& p = out.params;
    p.K = held.value().params.K.template cast<Scalar>();
    const double measured =
        std::sqrt(noise.theta * noise.theta +
                  out.manoeuvre.pitch_error * out.manoeuvre.pitch_error * 3.14159265358979 / 2);
    p.band = static_cast<Scalar>(3 * measured);
    p.release = static_cast<Scalar>(9 * measured);
    p.samples = static_cast<int>(std::ceil(t.entry_time / d.T)) + 1;
    // Still: the reference moves less than a band over the entry time.
    p.still_rate = static_cast<Scalar>(3 * measured / std::max(t.entry_time, d.T));
    const Status st = p.validate();
    if (!st) return st.error();
    return out;
  }
  return Error{"noise", "no input weight up to 1e12 r meets the holding targets", noise.theta};
}

}  // namespace aug::control

// SPDX-License-Identifier: MIT
#pragma once
// What the controller receives of the glider's state: per measured quantity a bias, seeded
// Gaussian noise, quantisation and a delay in samples, part of the simulated world (not the
// controller). A quantity without a model is measured exactly; the default is the exact state.
//   y = quantum * round((x(t - delay Ts) + bias + sigma n) / quantum),   n ~ N(0, 1)
// One std::mt19937_64 seeded per run draws every noise sample in a fixed order, so a seed makes
// a noisy run reproducible byte for byte (with the same standard library).

#include <array>
#include <cmath>
#include <cstdint>
#include <random>

#include "aug/core/result.hpp"
#include "aug/model/state.hpp"

namespace aug::sim {

/// The measurement model of one quantity.
struct SensorModel {
  static constexpr int max_delay = 64;  ///< [samples]
  bool present = false;                 ///< false: measured exactly
  double sigma = 0;                     ///< noise standard deviation [SI unit of the quantity]
  double bias = 0;                      ///< [SI unit]
  double quantum = 0;                   ///< quantisation step [SI unit]; 0: none
  int delay = 0;                        ///< [samples], 0..max_delay

  [[nodiscard]] Status validate() const noexcept {
    if (!std::isfinite(sigma) || sigma < 0) return Error{"sigma", "must be >= 0", sigma};
    if (!std::isfinite(bias)) return Error{"bias", "must be finite", bias};
    if (!std::isfinite(quantum) || quantum < 0) return Error{"quantum", "must be >= 0", quantum};
    if (delay < 0 || delay > max_delay)
      return Error{"delay", "must be 0..64 samples", double(delay), true, double(max_delay)};
    return Ok{};
  }
};

/// The measured quantities, by state index (x is never measured: no GPS under water).
struct SensorSet {
  static constexpr std::array<int, 8> quantities{state::theta, state::omega2,   state::z,
                                                 state::r_p1,  state::r_p1_dot, state::m_b,
                                                 state::v1,    state::v3};
  std::array<SensorModel, state::size> by_state{};  ///< indexed by state index
  std::uint64_t seed = 1;

  bool exact() const noexcept {
    for (const auto& s : by_state)
      if (s.present) return false;
    return true;
  }
  [[nodiscard]] Status validate() const noexcept {
    for (const auto& s : by_state)
      if (const Status st = s.validate(); !st) return st;
    return Ok{};
  }
};

/// The sensors of one run: measure() once per control sample, in time order.
class Sensors {
 public:
  explicit Sensors(const SensorSet& set) : set_(set), rng_(set.seed), exact_(set.exact()) {}

  /// What the controller sees at this sample of the true state x.
  GliderState<double> measure(const GliderState<double>& x) {
    if (exact_) return x;
    history_[head_] = x;
    const int cap = SensorModel::max_delay + 1;
    GliderState<double> y = x;
    for (int i : SensorSet::quantities) {
      const SensorModel& s = set_.by_state[i];
      if (!s.present) continue;
      const int lag = s.delay < count_ ? s.delay : count_;  // before enough history: the oldest
      double v = history_[(head_ + cap - lag) % cap][i] + s.bias;
      if (s.sigma > 0) v += s.sigma * normal_(rng_);
      if (s.quantum > 0) v = s.quantum * std::round(v / s.quantum);
      y[i] = v;
    }
    head_ = (head_ + 1) % cap;
    if (count_ < SensorModel::max_delay) ++count_;
    return y;
  }

 private:
  SensorSet set_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::array<GliderState<double>, SensorModel::max_delay + 1> history_{};
  int head_ = 0, count_ = 0;
  bool exact_ = true;
};

}  // namespace aug::sim

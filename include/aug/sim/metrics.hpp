#pragma once
// Performance numbers of one glider run (docs/metrics.md defines them), computed online from the
// trace rows as they are produced: nothing but a window of the last `tail_window` seconds is
// kept, so memory does not grow with the run's duration.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "aug/sim/trace.hpp"

namespace aug::sim {

struct Metrics {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double theta_settling_time = nan;  ///< [s] entry into the 2 % band of the pitch step for good
  double theta_sse = nan;            ///< [rad] mean |theta - theta_ref| over the last 10 s
  double m_em_settling_time = nan;   ///< [s] same for the net buoyancy
  double m_em_sse = nan;             ///< [kg]
  double s1_band = nan;              ///< [rad/s] max |s1| after the pitch has settled
  double s2_band = nan;              ///< [kg] max |s2| after the pitch has settled
  double iae_theta = 0;              ///< [rad s] integral of |theta - theta_ref|
  double w1_total_variation = 0;     ///< [m/s^2] sum |w1_k - w1_(k-1)|: the chattering measure
  double u_b_total_variation = 0;    ///< [kg/s]
};

namespace detail {
/// Entry into a band for good: the last time |e| entered a band of 2 % of the first |e|.
class SettlingTracker {
 public:
  /// Returns true when this row is inside the band.
  bool add(double t, double abs_error) {
    if (first_) {
      band_ = 0.02 * abs_error;
      first_ = false;
    }
    const bool in = abs_error <= band_;
    if (in && !inside_) {
      t_entry_ = t;
      entered_ = true;
    }
    inside_ = in;
    return in;
  }
  bool inside() const noexcept { return inside_; }
  bool just_entered() const noexcept { return entered_; }
  void clear_entered() noexcept { entered_ = false; }
  double time() const noexcept { return inside_ ? t_entry_ : Metrics::nan; }

 private:
  bool first_ = true, inside_ = false, entered_ = false;
  double band_ = 0, t_entry_ = Metrics::nan;
};
}  // namespace detail

/// Metrics of a run, fed one row at a time (in time order).
class MetricsAccumulator {
 public:
  static constexpr double tail_window = 10.0;  ///< [s] of the steady-state errors

  /// `window_rows`: the most rows the last tail_window seconds can hold (the buffer's size).
  explicit MetricsAccumulator(std::size_t window_rows) : tail_(window_rows > 0 ? window_rows : 1) {}

  /// For rows every `sample_time` seconds.
  static MetricsAccumulator for_sample_time(double sample_time) {
    return MetricsAccumulator(std::size_t(std::min(1e9, std::ceil(tail_window / sample_time))) + 2);
  }

  void add(const TraceRow& r) {
    const double e_theta = std::abs(r.x[state::theta] - r.theta_ref);
    const double e_m_em = std::abs(r.m_em - r.m_em_ref);
    theta_.add(r.t, e_theta);
    m_em_.add(r.t, e_m_em);
    // Bands: max |s| since the pitch last entered its band (the settling time, if it stays).
    if (theta_.just_entered()) {
      s1_band_ = 0;
      s2_band_ = 0;
      theta_.clear_entered();
    }
    if (theta_.inside()) {
      s1_band_ = std::max(s1_band_, std::abs(r.s1));
      s2_band_ = std::max(s2_band_, std::abs(r.s2));
    }
    if (rows_ > 0) {
      m_.iae_theta += 0.5 * (e_theta_prev_ + e_theta) * (r.t - t_prev_);
      m_.w1_total_variation += std::abs(r.w1 - w1_prev_);
      m_.u_b_total_variation += std::abs(r.u_b - u_b_prev_);
    }
    e_theta_prev_ = e_theta;
    t_prev_ = r.t;
    w1_prev_ = r.w1;
    u_b_prev_ = r.u_b;
    tail_[head_] = {r.t, e_theta, e_m_em};
    head_ = (head_ + 1) % tail_.size();
    if (stored_ < tail_.size()) ++stored_;
    ++rows_;
  }

  Metrics result() const {
    Metrics m = m_;
    if (rows_ == 0) return Metrics{};
    m.theta_settling_time = theta_.time();
    m.m_em_settling_time = m_em_.time();
    if (std::isfinite(m.theta_settling_time)) {
      m.s1_band = s1_band_;
      m.s2_band = s2_band_;
    }
    // Mean |error| over the rows of the last tail_window seconds, oldest first.
    const double t0 = t_prev_ - tail_window;
    double sum_theta = 0, sum_m_em = 0;
    long n = 0;
    const std::size_t cap = tail_.size();
    for (std::size_t i = 0; i < stored_; ++i) {
      const Tail& e = tail_[(head_ + cap - stored_ + i) % cap];
      if (e.t < t0) continue;
      sum_theta += e.theta;
      sum_m_em += e.m_em;
      ++n;
    }
    m.theta_sse = n ? sum_theta / double(n) : Metrics::nan;
    m.m_em_sse = n ? sum_m_em / double(n) : Metrics::nan;
    return m;
  }

 private:
  struct Tail {
    double t, theta, m_em;
  };
  Metrics m_{};
  detail::SettlingTracker theta_{}, m_em_{};
  double s1_band_ = 0, s2_band_ = 0;
  double e_theta_prev_ = 0, t_prev_ = 0, w1_prev_ = 0, u_b_prev_ = 0;
  std::vector<Tail> tail_;
  std::size_t head_ = 0, stored_ = 0;
  long rows_ = 0;
};

/// Metrics of a stored trace (rows in time order).
inline Metrics compute_metrics(const std::vector<TraceRow>& tr) {
  if (tr.empty()) return Metrics{};
  MetricsAccumulator acc(tr.size());
  for (const auto& r : tr)
    acc.add(r);
  return acc.result();
}

}  // namespace aug::sim

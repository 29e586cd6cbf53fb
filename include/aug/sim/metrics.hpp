#pragma once
// Performance numbers of one run, computed from its trace (README "Metrics" defines them).

#include <cmath>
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
/// First time after which |y - ref| stays within 2 % of |ref - y(0)|; NaN if it never does.
template <class Get, class Ref>
double settling_time(const std::vector<TraceRow>& tr, Get y, Ref ref) {
  if (tr.empty()) return Metrics::nan;
  const double band = 0.02 * std::abs(ref(tr.front()) - y(tr.front()));
  double t_settle = Metrics::nan;
  bool inside = false;
  for (const auto& r : tr) {
    const bool in = std::abs(y(r) - ref(r)) <= band;
    if (in && !inside) t_settle = r.t;
    inside = in;
  }
  return inside ? t_settle : Metrics::nan;
}

template <class Get, class Ref>
double mean_abs_error_tail(const std::vector<TraceRow>& tr, Get y, Ref ref, double window) {
  if (tr.empty()) return Metrics::nan;
  const double t0 = tr.back().t - window;
  double sum = 0;
  long n = 0;
  for (const auto& r : tr) {
    if (r.t < t0) continue;
    sum += std::abs(y(r) - ref(r));
    ++n;
  }
  return n ? sum / double(n) : Metrics::nan;
}
}  // namespace detail

inline Metrics compute_metrics(const std::vector<TraceRow>& tr) {
  Metrics m;
  if (tr.empty()) return m;
  const auto theta = [](const TraceRow& r) { return r.x[state::theta]; };
  const auto theta_ref = [](const TraceRow& r) { return r.theta_ref; };
  const auto m_em = [](const TraceRow& r) { return r.m_em; };
  const auto m_em_ref = [](const TraceRow& r) { return r.m_em_ref; };
  m.theta_settling_time = detail::settling_time(tr, theta, theta_ref);
  m.m_em_settling_time = detail::settling_time(tr, m_em, m_em_ref);
  m.theta_sse = detail::mean_abs_error_tail(tr, theta, theta_ref, 10.0);
  m.m_em_sse = detail::mean_abs_error_tail(tr, m_em, m_em_ref, 10.0);
  if (std::isfinite(m.theta_settling_time)) {
    m.s1_band = 0;
    m.s2_band = 0;
  }
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const TraceRow& r = tr[k];
    if (k > 0) {
      const TraceRow& p = tr[k - 1];
      m.iae_theta +=
          0.5 * (std::abs(theta(p) - p.theta_ref) + std::abs(theta(r) - r.theta_ref)) * (r.t - p.t);
      m.w1_total_variation += std::abs(r.w1 - p.w1);
      m.u_b_total_variation += std::abs(r.u_b - p.u_b);
    }
    if (std::isfinite(m.theta_settling_time) && r.t >= m.theta_settling_time) {
      m.s1_band = std::max(m.s1_band, std::abs(r.s1));
      m.s2_band = std::max(m.s2_band, std::abs(r.s2));
    }
  }
  return m;
}

}  // namespace aug::sim

// SPDX-License-Identifier: MIT
#pragma once
// Performance numbers of one glider run (docs/metrics.md defines them), computed online from the
// trace rows as they are produced: nothing but a window of the last `tail_window` seconds is
// kept, so memory does not grow with the run's duration. `Columns<Metrics>::list` declares the
// numeric columns of metrics.csv once.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "aug/record/trace.hpp"

namespace aug::sim {

struct Metrics {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double theta_settling_time = nan;  ///< [s] entry into the pitch band for good
  double theta_sse = nan;            ///< [rad] mean |theta - theta_target| over the last 10 s
  double m_em_settling_time = nan;   ///< [s] same for the net buoyancy
  double m_em_sse = nan;             ///< [kg]
  // Bands and rates: over the steady window, the last steady_window (20) s of a completed run,
  // from the loop's settling time if that is later.
  double s1_band = nan;              ///< [rad/s] max |s1|
  double s_m_band = nan;             ///< [m/s] max |inner mass surface|
  double s2_band = nan;              ///< [kg] max |s2|
  double iae_theta = 0;              ///< [rad s] integral of |theta - theta_target|
  double w1_total_variation = 0;     ///< [m/s^2] sum |w1_k - w1_(k-1)|: the chattering measure
  double u_b_total_variation = 0;    ///< [kg/s]
  double mass_travel_rate = nan;     ///< [m/min] moving-mass travel per minute
  double ballast_pumped_rate = nan;  ///< [kg/min] ballast moved per minute
  double alpha_peak = 0;             ///< [rad] max |alpha| over the run
  double saturated_time = nan;       ///< [s] first time an actuator sat at a limit too long
  // What a pilot reads (through-water speed V, depth rate over ground z_dot):
  double speed_mean = nan;        ///< [m/s] mean V over the steady window (last 20 s)
  double depth_rate_mean = nan;   ///< [m/s] mean z_dot over the steady window
  double speed_min = nan;         ///< [m/s] min V over the run
  double depth_rate_error = nan;  ///< [m/s] mean |z_dot - z_dot_ref| over the steady window
  double stalled_time = nan;      ///< [s] when the speed had been below the stall speed too long
  // Settling a pilot reads (bands in SettlingTolerance) and the drives' activity after settling:
  double xi_settling_time = nan;          ///< [s] glide angle (through the water) into its band
  double speed_settling_time = nan;       ///< [s] speed through the water into its band
  double depth_rate_settling_time = nan;  ///< [s] |z_dot - z_dot_ref| into its band
  double mass_settled_travel_rate = nan;  ///< [m/min] mass travel per minute after pitch settling
  double pump_switch_rate = nan;  ///< [1/min] changes of sign(u_b) per minute after m_em settling
  /// [1] max of the trace's margin (|u_eq + z| / limit of the cascade's inner and buoyancy
  /// loops) over the steady window once the pitch settled
  double margin_peak = nan;
  // The whole run (any run; a mission's are its totals, the sums of yos.csv):
  double distance_ground = 0;  ///< [m] horizontal displacement over ground
  double distance_water = 0;   ///< [m] the same through the water
  double E_pump = 0;           ///< [J] docs/model.md "Energy"
  double E_drive = 0;          ///< [J]
  double E_hotel = 0;          ///< [J]
  double E_total = 0;          ///< [J]
  double energy_per_km = nan;  ///< [J/km] E_total per km of |distance_ground|
  double mass_travel = 0;      ///< [m] sum |d r_p1|
  double ballast_pumped = 0;   ///< [kg] sum |d m_b|
  // A mission's legs (NaN without [mission]; yo_log.hpp's apply_mission):
  double yos_complete = nan;          ///< yos flown to their end
  double leg_xi_error_max = nan;      ///< [deg] worst leg's max |xi - xi_target| after transient
  double leg_xi_error_mean = nan;     ///< [deg] mean over every leg's rows after the transient
  double leg_xi_settling_max = nan;   ///< [s] worst leg's glide-angle settling after its switch
  double overshoot_max = nan;         ///< [m] worst depth overshoot at an inflection
  double leg_depth_rate_error = nan;  ///< [m/s] mean |z_dot - z_dot_ref| after the transients
};

/// A stall: the speed through the water below speed_fraction x the reference trim's speed
/// (V_ref) for longer than `time`. V_ref NaN: not detected.
struct StallDetection {
  double V_ref = std::numeric_limits<double>::quiet_NaN();  ///< [m/s]
  double speed_fraction = 0.5;
  double time = 30.0;  ///< [s]
};

/// The settling bands: 2 % of the step, but never narrower than these [rad, kg].
struct SettlingTolerance {
  double theta = 0.1 * 3.14159265358979323846 / 180.0;  ///< 0.1 deg
  double m_em = 1e-3;                                   ///< 1 g
  double xi = 0.1 * 3.14159265358979323846 / 180.0;     ///< 0.1 deg
  double speed = 0.005;                                 ///< [m/s]
  double depth_rate = 0.01;                             ///< [m/s] (1 cm/s)
};

/// What the glide is asked to be (the reference trim's glide angle and speed); NaN: the glide
/// angle and speed settling are not measured.
struct GlideTarget {
  double xi = std::numeric_limits<double>::quiet_NaN();  ///< [rad]
  double V = std::numeric_limits<double>::quiet_NaN();   ///< [m/s]
};

/// The metrics that judge one manoeuvre (a step from t = 0 against one target, the last 10 s and
/// 20 s of the run): NaN for a mission, whose last seconds are one leg (docs/metrics.md
/// "Missions in metrics.csv").
inline constexpr std::array<double Metrics::*, 18> single_manoeuvre_metrics{
    &Metrics::theta_settling_time,
    &Metrics::theta_sse,
    &Metrics::m_em_settling_time,
    &Metrics::m_em_sse,
    &Metrics::s1_band,
    &Metrics::s_m_band,
    &Metrics::s2_band,
    &Metrics::mass_travel_rate,
    &Metrics::ballast_pumped_rate,
    &Metrics::speed_mean,
    &Metrics::depth_rate_mean,
    &Metrics::depth_rate_error,
    &Metrics::xi_settling_time,
    &Metrics::speed_settling_time,
    &Metrics::depth_rate_settling_time,
    &Metrics::mass_settled_travel_rate,
    &Metrics::pump_switch_rate,
    &Metrics::margin_peak};

namespace detail {
/// Entry into a band for good: the last time |e| entered max(2 % of the first |e|, floor).
class SettlingTracker {
 public:
  explicit SettlingTracker(double floor = 0) : floor_(floor) {}
  void add(double t, double abs_error) {
    if (first_) {
      band_ = std::max(0.02 * abs_error, floor_);
      first_ = false;
    }
    const bool in = abs_error <= band_;
    entered_ = in && !inside_;
    if (entered_) t_entry_ = t;
    inside_ = in;
  }
  bool inside() const noexcept { return inside_; }
  bool just_entered() const noexcept { return entered_; }
  double time() const noexcept { return inside_ ? t_entry_ : Metrics::nan; }

 private:
  double floor_ = 0, band_ = 0, t_entry_ = Metrics::nan;
  bool first_ = true, inside_ = false, entered_ = false;
};

/// Max |s| and travel sum |dy| since a loop last entered its band.
struct SinceSettled {
  double band = 0, band2 = 0, travel = 0, t0 = 0, margin = 0;
  void restart(double t) { *this = {0, 0, 0, t, 0}; }
};
}  // namespace detail

/// Metrics of a run, fed one row at a time (in time order).
class MetricsAccumulator {
 public:
  static constexpr double tail_window = 10.0;  ///< [s] of the steady-state errors

  static constexpr double steady_window = 20.0;  ///< [s] of the steady-state bands and rates

  /// `window_rows`: the most rows the last tail_window seconds can hold (the buffer's size);
  /// `t_end`: the run's planned end [s] (the steady window is its last steady_window seconds).
  MetricsAccumulator(std::size_t window_rows, double t_end, SettlingTolerance tol = {})
      : theta_(tol.theta),
        m_em_(tol.m_em),
        xi_(tol.xi),
        speed_(tol.speed),
        depth_rate_(tol.depth_rate),
        steady_from_(t_end - steady_window),
        tail_(window_rows > 0 ? window_rows : 1) {}

  /// For rows every `sample_time` seconds up to `t_end`.
  static MetricsAccumulator for_run(double sample_time, double t_end, SettlingTolerance tol = {}) {
    return MetricsAccumulator(std::size_t(std::min(1e9, std::ceil(tail_window / sample_time))) + 2,
                              t_end, tol);
  }

  /// Flag a stall (Metrics::stalled_time) as `stall` defines it.
  void set_stall(const StallDetection& stall) noexcept { stall_ = stall; }
  /// Measure the glide angle and speed settling against `target`.
  void set_glide(const GlideTarget& target) noexcept { glide_ = target; }

  /// A mission's run: the single-manoeuvre metrics (single_manoeuvre_metrics) do not apply to
  /// it, so they are not computed and result() gives them as NaN.
  void set_mission() noexcept { manoeuvre_ = false; }

  void add(const TraceRow& r) {
    // Speed and depth rate: the run's minimum, the stall.
    m_.speed_min = rows_ == 0 ? r.V : std::min(m_.speed_min, r.V);
    if (std::isfinite(stall_.V_ref) && !std::isfinite(m_.stalled_time)) {
      if (r.V < stall_.speed_fraction * stall_.V_ref) {
        if (!std::isfinite(slow_since_)) slow_since_ = r.t;
        if (r.t - slow_since_ > stall_.time) m_.stalled_time = r.t;
      } else {
        slow_since_ = Metrics::nan;
      }
    }
    const double e_theta = std::abs(r.x[state::theta] - r.theta_target);
    if (manoeuvre_) add_manoeuvre(r, e_theta);
    if (rows_ > 0) {
      const double dx = r.x[state::x] - prev_.x;
      m_.distance_ground += dx;
      m_.distance_water += dx - 0.5 * (r.u_water + prev_.u_water) * (r.t - prev_.t);
      m_.mass_travel += std::abs(r.x[state::r_p1] - prev_.r_p1);
      m_.ballast_pumped += std::abs(r.x[state::m_b] - prev_.m_b);
      m_.iae_theta += 0.5 * (e_theta_prev_ + e_theta) * (r.t - prev_.t);
      m_.w1_total_variation += std::abs(r.w1 - prev_.w1);
      m_.u_b_total_variation += std::abs(r.u_b - prev_.u_b);
    }
    m_.alpha_peak = std::max(m_.alpha_peak, std::abs(r.alpha));
    if (r.saturated != 0 && !std::isfinite(m_.saturated_time)) m_.saturated_time = r.t;
    e_theta_prev_ = e_theta;
    prev_ = {r.t,  r.x[state::x], r.x[state::r_p1], r.x[state::m_b], r.u_water,
             r.w1, r.u_b,         r.E_pump,         r.E_drive,       r.E_hotel};
    ++rows_;
  }

  /// The metrics so far. `completed`: the run reached its duration; settling (and what is
  /// measured after it) is reported only then.
  Metrics result(bool completed = true) const {
    Metrics m = m_;
    if (rows_ == 0) return Metrics{};
    const double t_end = prev_.t;
    // The energy columns of the rows are running totals from 0 at the first row.
    m.E_pump = prev_.E_pump;
    m.E_drive = prev_.E_drive;
    m.E_hotel = prev_.E_hotel;
    m.E_total = m.E_pump + m.E_drive + m.E_hotel;
    if (std::abs(m.distance_ground) > 0)
      m.energy_per_km = m.E_total / (std::abs(m.distance_ground) / 1000);
    if (completed) {
      m.theta_settling_time = theta_.time();
      m.m_em_settling_time = m_em_.time();
      m.xi_settling_time = xi_.time();
      m.speed_settling_time = speed_.time();
      m.depth_rate_settling_time = depth_rate_.time();
    }
    if (std::isfinite(m.theta_settling_time) && t_end > settled_mass_.t0)
      m.mass_settled_travel_rate = settled_mass_.travel / (t_end - settled_mass_.t0) * 60.0;
    if (std::isfinite(m.m_em_settling_time) && t_end > settled_pump_.t0)
      m.pump_switch_rate = settled_pump_.travel / (t_end - settled_pump_.t0) * 60.0;
    if (std::isfinite(m.theta_settling_time)) {
      m.s1_band = pitch_.band;
      m.s_m_band = pitch_.band2;
      m.margin_peak = pitch_.margin;
      if (t_end > pitch_.t0) m.mass_travel_rate = pitch_.travel / (t_end - pitch_.t0) * 60.0;
    }
    if (std::isfinite(m.m_em_settling_time)) {
      m.s2_band = buoyancy_.band;
      if (t_end > buoyancy_.t0)
        m.ballast_pumped_rate = buoyancy_.travel / (t_end - buoyancy_.t0) * 60.0;
    }
    // Mean |error| over the rows of the last tail_window seconds, oldest first.
    const double t0 = t_end - tail_window;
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
    if (steady_rows_ > 0) {
      m.speed_mean = sum_V_ / double(steady_rows_);
      m.depth_rate_mean = sum_z_dot_ / double(steady_rows_);
      m.depth_rate_error = sum_z_dot_error_ / double(steady_rows_);
    }
    m.theta_sse = n ? sum_theta / double(n) : Metrics::nan;
    m.m_em_sse = n ? sum_m_em / double(n) : Metrics::nan;
    if (!manoeuvre_)
      for (double Metrics::*f : single_manoeuvre_metrics)
        m.*f = Metrics::nan;
    return m;
  }

 private:
  /// The settling, the steady window's bands, rates and means and the last tail_window's errors.
  void add_manoeuvre(const TraceRow& r, double e_theta) {
    if (r.t >= steady_from_) {
      sum_V_ += r.V;
      sum_z_dot_ += r.z_dot;
      sum_z_dot_error_ += std::abs(r.z_dot - r.z_dot_ref);
      ++steady_rows_;
    }
    const double e_m_em = std::abs(r.m_em - r.m_em_ref);
    theta_.add(r.t, e_theta);
    m_em_.add(r.t, e_m_em);
    if (std::isfinite(glide_.xi)) xi_.add(r.t, std::abs(r.xi - glide_.xi));
    if (std::isfinite(glide_.V)) speed_.add(r.t, std::abs(r.V - glide_.V));
    if (std::isfinite(r.z_dot_ref)) depth_rate_.add(r.t, std::abs(r.z_dot - r.z_dot_ref));
    // The drives after settling: mass travel since the pitch, pump switches since the net
    // buoyancy last entered its band.
    if (theta_.just_entered()) settled_mass_.restart(r.t);
    if (m_em_.just_entered()) {
      settled_pump_.restart(r.t);
      pump_sign_ = (r.u_b > 0) - (r.u_b < 0);
    }
    // Steady-state bands and rates: rows of the steady window since the loop last settled.
    if (theta_.just_entered() || (theta_.inside() && crossing(r.t))) pitch_.restart(r.t);
    if (m_em_.just_entered() || (m_em_.inside() && crossing(r.t))) buoyancy_.restart(r.t);
    const bool steady = r.t >= steady_from_;
    if (rows_ > 0) {
      const double dr_p1 = std::abs(r.x[state::r_p1] - prev_.r_p1);
      const double dm_b = std::abs(r.x[state::m_b] - prev_.m_b);
      if (steady && theta_.inside() && r.t > pitch_.t0) pitch_.travel += dr_p1;
      if (steady && m_em_.inside() && r.t > buoyancy_.t0) buoyancy_.travel += dm_b;
      if (theta_.inside() && r.t > settled_mass_.t0) settled_mass_.travel += dr_p1;
      if (m_em_.inside() && r.t > settled_pump_.t0) {
        const int sign = (r.u_b > 0) - (r.u_b < 0);
        if (sign != pump_sign_) settled_pump_.travel += 1;  // a switch: on, off or reversed
        pump_sign_ = sign;
      }
    }
    if (steady && theta_.inside()) {
      pitch_.band = std::max(pitch_.band, std::abs(r.s1));
      pitch_.band2 = std::max(pitch_.band2, std::abs(r.s_m));
      pitch_.margin = std::max(pitch_.margin, r.margin);
    }
    if (steady && m_em_.inside()) buoyancy_.band = std::max(buoyancy_.band, std::abs(r.s2));
    tail_[head_] = {r.t, e_theta, e_m_em};
    if (++head_ == tail_.size()) head_ = 0;
    if (stored_ < tail_.size()) ++stored_;
  }

  // The first row of the steady window: a settled loop's counts start again there.
  bool crossing(double t) const noexcept { return t >= steady_from_ && prev_.t < steady_from_; }

  struct Tail {
    double t, theta, m_em;
  };
  /// What the next row needs of the previous one (and result() of the last).
  struct Previous {
    double t, x, r_p1, m_b, u_water, w1, u_b, E_pump, E_drive, E_hotel;
  };
  Metrics m_{};
  bool manoeuvre_ = true;  ///< false: a mission (set_mission)
  detail::SettlingTracker theta_, m_em_, xi_, speed_, depth_rate_;
  GlideTarget glide_{};
  detail::SinceSettled settled_mass_{}, settled_pump_{};  ///< travel: [m], switches
  int pump_sign_ = 0;
  double steady_from_ = 0;
  detail::SinceSettled pitch_{}, buoyancy_{};
  double e_theta_prev_ = 0;
  Previous prev_{};
  std::vector<Tail> tail_;
  std::size_t head_ = 0, stored_ = 0;
  long rows_ = 0;
  StallDetection stall_{};
  double slow_since_ = Metrics::nan;
  double sum_V_ = 0, sum_z_dot_ = 0, sum_z_dot_error_ = 0;
  long steady_rows_ = 0;
};

/// Metrics of a stored trace (rows in time order) of a completed run.
inline Metrics compute_metrics(const std::vector<TraceRow>& tr, SettlingTolerance tol = {}) {
  if (tr.empty()) return Metrics{};
  MetricsAccumulator acc(tr.size(), tr.back().t, tol);
  for (const auto& r : tr)
    acc.add(r);
  return acc.result();
}

/// One numeric column of metrics.csv.
struct MetricColumn {
  const char* name;
  const char* unit;
  const char* meaning;
  double Metrics::*value;
};

template <>
struct Columns<Metrics> {
  static constexpr std::array<MetricColumn, 40> list{{
      {"theta_settling_time", "s", "entry into the pitch band for good (completed runs)",
       &Metrics::theta_settling_time},
      {"theta_sse", "rad", "mean |theta - theta_target| over the last 10 s", &Metrics::theta_sse},
      {"m_em_settling_time", "s", "entry into the net-buoyancy band for good (completed runs)",
       &Metrics::m_em_settling_time},
      {"m_em_sse", "kg", "mean |m_em - m_em_ref| over the last 10 s", &Metrics::m_em_sse},
      {"s1_band", "rad/s", "max |s1| in the steady window (last 20 s, once the pitch settled)",
       &Metrics::s1_band},
      {"s_m_band", "m/s", "max |inner mass surface| in the steady window (cascade)",
       &Metrics::s_m_band},
      {"s2_band", "kg", "max |s2| in the last 20 s, once the net buoyancy settled",
       &Metrics::s2_band},
      {"iae_theta", "rad s", "integral of |theta - theta_target|", &Metrics::iae_theta},
      {"w1_total_variation", "m/s^2", "sum of |w1_k - w1_(k-1)|: chattering",
       &Metrics::w1_total_variation},
      {"u_b_total_variation", "kg/s", "sum of |u_b_k - u_b_(k-1)|", &Metrics::u_b_total_variation},
      {"mass_travel_rate", "m/min", "moving-mass travel per minute in the steady window",
       &Metrics::mass_travel_rate},
      {"ballast_pumped_rate", "kg/min", "ballast moved per minute in the last 20 s, once settled",
       &Metrics::ballast_pumped_rate},
      {"alpha_peak", "rad", "max |alpha| over the run", &Metrics::alpha_peak},
      {"saturated_time", "s", "first time an actuator sat at its limit longer than allowed",
       &Metrics::saturated_time},
      {"speed_mean", "m/s", "mean speed through the water in the steady window (last 20 s)",
       &Metrics::speed_mean},
      {"depth_rate_mean", "m/s", "mean depth rate (down positive) in the steady window",
       &Metrics::depth_rate_mean},
      {"speed_min", "m/s", "minimum speed through the water over the run", &Metrics::speed_min},
      {"depth_rate_error", "m/s",
       "mean |z_dot - z_dot_ref| in the steady window (z_dot_ref: the guidance command, else the "
       "trim's)",
       &Metrics::depth_rate_error},
      {"stalled_time", "s",
       "when the speed had been below the stall fraction of the reference trim's too long",
       &Metrics::stalled_time},
      {"xi_settling_time", "s",
       "entry into the glide-angle band (through the water; 2 % of the step, >= 0.1 deg) for good",
       &Metrics::xi_settling_time},
      {"speed_settling_time", "s",
       "entry into the speed band (2 % of the step, >= 5 mm/s) of the reference speed for good",
       &Metrics::speed_settling_time},
      {"depth_rate_settling_time", "s",
       "entry into |z_dot - z_dot_ref| <= 1 cm/s (or 2 % of the first error) for good",
       &Metrics::depth_rate_settling_time},
      {"mass_settled_travel_rate", "m/min",
       "moving-mass travel per minute from the pitch settling time to the end",
       &Metrics::mass_settled_travel_rate},
      {"pump_switch_rate", "1/min",
       "changes of sign(u_b) (on, off, reversed) per minute after the net buoyancy settled",
       &Metrics::pump_switch_rate},
      {"margin_peak", "1",
       "max of the trace's margin (|u_eq + z| / limit, the cascade's inner and buoyancy loops) in "
       "the steady window once the pitch settled",
       &Metrics::margin_peak},
      {"distance_ground", "m", "horizontal displacement over ground over the run",
       &Metrics::distance_ground},
      {"distance_water", "m",
       "horizontal displacement through the water (distance_ground minus the water's drift)",
       &Metrics::distance_water},
      {"E_pump", "J", "buoyancy pump energy over the run (pumping out + valve)", &Metrics::E_pump},
      {"E_drive", "J", "moving-mass drive energy over the run", &Metrics::E_drive},
      {"E_hotel", "J", "hotel load over the run", &Metrics::E_hotel},
      {"E_total", "J", "all consumers over the run", &Metrics::E_total},
      {"energy_per_km", "J/km", "E_total per km of abs(distance_ground)", &Metrics::energy_per_km},
      {"mass_travel", "m", "sum of abs(d r_p1) over the run", &Metrics::mass_travel},
      {"ballast_pumped", "kg", "sum of abs(d m_b) over the run", &Metrics::ballast_pumped},
      {"yos_complete", "1", "missions: yos flown to their end (nan without [mission])",
       &Metrics::yos_complete},
      {"leg_xi_error_max", "deg",
       "missions: the worst leg's max abs(xi - xi_target) after its transient",
       &Metrics::leg_xi_error_max},
      {"leg_xi_error_mean", "deg",
       "missions: mean abs(xi - xi_target) over every leg's rows after its transient",
       &Metrics::leg_xi_error_mean},
      {"leg_xi_settling_max", "s",
       "missions: the worst leg's glide-angle settling time after its switch (nan: a leg ended "
       "outside its band)",
       &Metrics::leg_xi_settling_max},
      {"overshoot_max", "m", "missions: the worst depth overshoot at an inflection (bottom or top)",
       &Metrics::overshoot_max},
      {"leg_depth_rate_error", "m/s",
       "missions: mean abs(z_dot - z_dot_ref) over every leg's rows after its transient",
       &Metrics::leg_depth_rate_error},
  }};
};

}  // namespace aug::sim

// SPDX-License-Identifier: MIT
#pragma once
// Per-yo statistics of a mission (the rows of yos.csv, docs/metrics.md "Per yo"), accumulated
// online from the trace rows (leg, yo and energy columns set by the mission runner). One YoStats
// per yo is appended when the yo ends: memory grows with the number of yos, not of samples.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "aug/mission/mission.hpp"
#include "aug/record/columns.hpp"
#include "aug/record/metrics.hpp"
#include "aug/record/trace.hpp"

namespace aug::sim {

struct YoStats {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double yo = 0;               ///< 1-based
  double complete = 0;         ///< 1: reached z_climb (or the surface) again; 0: cut short
  double t_start = 0;          ///< [s]
  double duration = 0;         ///< [s]
  double distance_ground = 0;  ///< [m] horizontal displacement over ground
  double distance_water = 0;   ///< [m] horizontal displacement through the water
  double E_pump = 0, E_drive = 0, E_hotel = 0, E_total = 0;  ///< [J]
  double energy_per_km = nan;                                ///< [J/km] E_total per km over ground
  double xi_error_dive = nan;       ///< [deg] mean |xi - xi_target| after the transient
  double xi_error_dive_max = nan;   ///< [deg] max of the same
  double xi_error_climb = nan;      ///< [deg]
  double xi_error_climb_max = nan;  ///< [deg]
  double overshoot_bottom = nan;    ///< [m] max z of the climb leg beyond z_dive
  double overshoot_top = nan;  ///< [m] z_climb - min z of the dive leg (the inflection starting
                               ///< it; NaN on yo 1, which starts from the initial glide)
  double mass_travel = 0;      ///< [m] sum |d r_p1|
  double ballast_pumped = 0;   ///< [kg] sum |d m_b|
};

template <>
struct Columns<YoStats> {
  using R = YoStats;
  static constexpr std::array<Column<R>, 19> list{{
      {"yo", "1", "yo number", [](const R& r) { return r.yo; }},
      {"complete", "1", "1: the yo ended at z_climb (or the surface); 0: cut short",
       [](const R& r) { return r.complete; }},
      {"t_start", "s", "start time", [](const R& r) { return r.t_start; }},
      {"duration", "s", "time", [](const R& r) { return r.duration; }},
      {"distance_ground", "m", "horizontal displacement over ground",
       [](const R& r) { return r.distance_ground; }},
      {"distance_water", "m", "horizontal displacement through the water",
       [](const R& r) { return r.distance_water; }},
      {"E_pump", "J", "buoyancy pump (pumping out + valve)", [](const R& r) { return r.E_pump; }},
      {"E_drive", "J", "moving-mass drive", [](const R& r) { return r.E_drive; }},
      {"E_hotel", "J", "hotel load", [](const R& r) { return r.E_hotel; }},
      {"E_total", "J", "all consumers", [](const R& r) { return r.E_total; }},
      {"energy_per_km", "J/km", "E_total per km over ground",
       [](const R& r) { return r.energy_per_km; }},
      {"xi_error_dive", "deg", "mean |xi - xi_target| of the dive after the transient",
       [](const R& r) { return r.xi_error_dive; }},
      {"xi_error_dive_max", "deg", "max |xi - xi_target| of the dive after the transient",
       [](const R& r) { return r.xi_error_dive_max; }},
      {"xi_error_climb", "deg", "mean |xi - xi_target| of the climb after the transient",
       [](const R& r) { return r.xi_error_climb; }},
      {"xi_error_climb_max", "deg", "max |xi - xi_target| of the climb after the transient",
       [](const R& r) { return r.xi_error_climb_max; }},
      {"overshoot_bottom", "m", "depth beyond z_dive after the bottom inflection",
       [](const R& r) { return r.overshoot_bottom; }},
      {"overshoot_top", "m", "height above z_climb after the top inflection starting this yo",
       [](const R& r) { return r.overshoot_top; }},
      {"mass_travel", "m", "moving-mass travel", [](const R& r) { return r.mass_travel; }},
      {"ballast_pumped", "kg", "ballast moved (in + out)",
       [](const R& r) { return r.ballast_pumped; }},
  }};
};

/// Accumulates YoStats from the rows of a mission run (in time order).
class YoLog {
 public:
  explicit YoLog(const MissionSpec& m) : m_(m) {
    yos_.reserve(std::size_t(std::min<long>(m.yos, 100000)));
  }

  void add(const TraceRow& r) {
    constexpr double deg = 180.0 / 3.14159265358979323846;
    const Sample now{r.t,
                     r.x[state::x],
                     r.u_water,
                     r.x[state::r_p1],
                     r.x[state::m_b],
                     {r.E_pump, r.E_drive, r.E_hotel}};
    if (has_prev_) {  // the interval from the previous row belongs to the yo it started in
      const double dt = now.t - prev_.t;
      const double dx = now.x - prev_.x;
      cur_.distance_ground += dx;
      cur_.distance_water += dx - 0.5 * (now.u_water + prev_.u_water) * dt;
      cur_.mass_travel += std::abs(now.r_p1 - prev_.r_p1);
      cur_.ballast_pumped += std::abs(now.m_b - prev_.m_b);
      if (r.yo != cur_.yo) {
        close(true, now);
        start(r);
      }
    } else {
      start(r);
    }
    // A switch of the references (dive <-> climb; the surfacing goes on with the climb's trim)
    // closes the leg's glide-angle settling and starts the next leg's.
    if (r.leg != prev_leg_ &&
        !(prev_leg_ == double(int(Leg::climb)) && r.leg == double(int(Leg::surfacing)))) {
      if (prev_leg_ >= 0) close_leg(true);
      switch_t_ = r.t;
      leg_xi_ = detail::SettlingTracker(tolerance_.xi);
    }
    leg_xi_.add(r.t, std::abs(r.xi - r.xi_target));
    if (r.leg != prev_leg_) {
      leg_start_ = r.t;
      prev_leg_ = r.leg;
    }
    const Leg leg = Leg(int(r.leg));
    const double z = r.x[state::z];
    if (leg == Leg::dive && cur_.yo > 1)
      cur_.overshoot_top = std::max(nan_to(cur_.overshoot_top), m_.z_climb - z);
    if (leg != Leg::dive)
      cur_.overshoot_bottom = std::max(nan_to(cur_.overshoot_bottom), z - m_.z_dive);
    if (r.t - leg_start_ >= m_.transient) {
      const double e = std::abs(r.xi - r.xi_target) * deg;
      Error& acc = leg == Leg::dive ? dive_ : climb_;
      acc.sum += e;
      acc.max = std::max(acc.max, e);
      ++acc.n;
      all_.sum += e;
      all_.max = std::max(all_.max, e);
      ++all_.n;
      if (std::isfinite(r.z_dot_ref)) {
        z_dot_error_sum_ += std::abs(r.z_dot - r.z_dot_ref);
        ++z_dot_rows_;
      }
    }
    prev_ = now;
    has_prev_ = true;
  }

  /// Ends the log; `completed`: the last yo reached its end (the mission finished).
  void finish(bool completed) {
    if (has_prev_) {
      close(completed, prev_);
      close_leg(completed);
    }
    has_prev_ = false;
  }

  const std::vector<YoStats>& yos() const noexcept { return yos_; }

  /// The whole mission's leg metrics into `m` (after finish()); the single-manoeuvre metrics
  /// that judge one step (settling from t = 0, the last 10 s and 20 s windows) do not apply to
  /// a mission and become NaN (docs/metrics.md "Missions").
  void apply_to(Metrics& m) const {
    constexpr double nan = Metrics::nan;
    for (double Metrics::*f : single_manoeuvre_metrics)
      m.*f = nan;
    double complete = 0, overshoot = nan;
    for (const YoStats& y : yos_) {
      complete += y.complete;
      for (double o : {y.overshoot_bottom, y.overshoot_top})
        if (std::isfinite(o)) overshoot = std::isfinite(overshoot) ? std::max(overshoot, o) : o;
    }
    m.yos_complete = complete;
    m.overshoot_max = overshoot;
    m.leg_xi_error_max = all_.n > 0 ? all_.max : nan;
    m.leg_xi_error_mean = all_.n > 0 ? all_.sum / double(all_.n) : nan;
    m.leg_xi_settling_max = legs_settled_ && legs_ > 0 ? worst_settling_ : nan;
    m.leg_depth_rate_error = z_dot_rows_ > 0 ? z_dot_error_sum_ / double(z_dot_rows_) : nan;
  }

 private:
  struct Error {
    double sum = 0, max = 0;
    long n = 0;
  };
  /// What the sums need of a row.
  struct Sample {
    double t = 0, x = 0, u_water = 0, r_p1 = 0, m_b = 0;
    std::array<double, 3> E{};
  };
  static double nan_to(double v) { return std::isfinite(v) ? v : -1e300; }

  /// Ends a leg's settling: the time from its switch to its entry into the band for good; a leg
  /// that ended outside it never settled. `ended`: the leg flew to its inflection (a leg cut
  /// short counts only if it had settled).
  void close_leg(bool ended) {
    if (leg_xi_.inside()) {
      worst_settling_ = std::max(worst_settling_, leg_xi_.time() - switch_t_);
      ++legs_;
    } else if (ended) {
      legs_settled_ = false;
      ++legs_;
    }
  }

  void start(const TraceRow& r) {
    cur_ = YoStats{};
    cur_.yo = r.yo;
    cur_.t_start = r.t;
    E0_ = {r.E_pump, r.E_drive, r.E_hotel};
    dive_ = climb_ = Error{};
  }
  /// Closes the yo at row `end` (its last interval's end).
  void close(bool complete, const Sample& end) {
    cur_.complete = complete ? 1 : 0;
    cur_.duration = end.t - cur_.t_start;
    cur_.E_pump = end.E[0] - E0_[0];
    cur_.E_drive = end.E[1] - E0_[1];
    cur_.E_hotel = end.E[2] - E0_[2];
    cur_.E_total = cur_.E_pump + cur_.E_drive + cur_.E_hotel;
    if (std::abs(cur_.distance_ground) > 0)
      cur_.energy_per_km = cur_.E_total / (std::abs(cur_.distance_ground) / 1000);
    if (dive_.n > 0) {
      cur_.xi_error_dive = dive_.sum / double(dive_.n);
      cur_.xi_error_dive_max = dive_.max;
    }
    if (climb_.n > 0) {
      cur_.xi_error_climb = climb_.sum / double(climb_.n);
      cur_.xi_error_climb_max = climb_.max;
    }
    yos_.push_back(cur_);
  }

  MissionSpec m_;
  std::vector<YoStats> yos_;
  YoStats cur_{};
  Sample prev_{};
  bool has_prev_ = false;
  double prev_leg_ = -1, leg_start_ = 0;
  std::array<double, 3> E0_{};
  Error dive_{}, climb_{};
  // The whole mission: every leg's rows after the transient, and the legs' settling.
  Error all_{};
  double z_dot_error_sum_ = 0;
  long z_dot_rows_ = 0;
  SettlingTolerance tolerance_{};
  detail::SettlingTracker leg_xi_{};
  double switch_t_ = 0, worst_settling_ = 0;
  long legs_ = 0;
  bool legs_settled_ = true;
};

}  // namespace aug::sim

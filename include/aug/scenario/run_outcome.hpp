// SPDX-License-Identifier: MIT
#pragma once
// What a scenario run returns, and the verdict of a completed one: in spec (`ok`), or
// saturated, stalled, off target or low on margin, with the reason in words.

#include <cmath>
#include <cstdio>
#include <vector>

#include "aug/mission/energy.hpp"
#include "aug/mission/yo_log.hpp"
#include "aug/record/metrics.hpp"
#include "aug/scenario/scenario.hpp"
#include "aug/sim/closed_loop.hpp"

namespace aug::sim {

/// A completed run in spec whose sliding loops use more than this share of an actuator's limit
/// in the steady window (Metrics::margin_peak) ends `low_margin`: z converges to minus the
/// disturbance, so the loop has less than a fifth of its authority left for a larger one
/// (docs/autopilot-rate.md "Margin warning").
constexpr double kMarginWarning = 0.8;

struct RunOutcome {
  RunResult result{};
  Metrics metrics{};
  EnergyUse energy{};             ///< the run's energy by consumer [J]
  std::vector<YoStats> yos{};     ///< a mission's yos (empty without a mission)
  bool mission_complete = false;  ///< every yo (and the surfacing) flown
};

/// The verdict of a completed run (status ok on entry). A single manoeuvre is judged on its
/// tracking: off its target pitch (never settled within 2 %, or beyond pitch_tolerance over the
/// last 10 s) it is `saturated` when an actuator also sat at its limit too long (out of
/// authority), else `off_target`; at a limit while the pitch still arrives is no fault
/// (saturated_time keeps it). A mission, whose legs have their own metrics, keeps the
/// time-at-limit rule.
inline void judge(const Scenario& sc, bool mission, RunOutcome& out) {
  if (out.result.status != RunStatus::ok) return;
  char off[160] = {};
  if (!mission) {
    const double e = out.metrics.theta_sse, deg = 180 / 3.14159265358979323846;
    if (!std::isfinite(out.metrics.theta_settling_time))
      std::snprintf(off, sizeof off,
                    "the pitch never settled within 2 %% of its step (mean error over the last "
                    "10 s %.3g deg)",
                    e * deg);
    else if (!(e <= sc.pitch_tolerance))
      std::snprintf(off, sizeof off,
                    "mean |theta - theta_target| over the last 10 s is %.3g deg, beyond "
                    "pitch_tolerance_deg = %.3g",
                    e * deg, sc.pitch_tolerance * deg);
  }
  const bool missed = off[0] != '\0';
  RunResult& r = out.result;
  if (std::isfinite(out.metrics.saturated_time) && (mission || missed)) {
    r.status = RunStatus::saturated;
    std::snprintf(r.reason, sizeof r.reason,
                  "saturated: an actuator at its limit for longer than the allowed time, flagged "
                  "at t=%.6g s%s%s",
                  out.metrics.saturated_time, missed ? "; off target: " : "", off);
  } else if (std::isfinite(out.metrics.stalled_time)) {
    r.status = RunStatus::stalled;
    std::snprintf(r.reason, sizeof r.reason,
                  "stalled: the speed through the water below %.3g m/s (%.0f %% of the reference "
                  "trim's) for longer than %.3g s, flagged at t=%.6g s (minimum %.3g m/s)",
                  sc.stall_speed_fraction * sc.reference.speed, 100 * sc.stall_speed_fraction,
                  sc.stall_time, out.metrics.stalled_time, out.metrics.speed_min);
  } else if (missed) {
    r.status = RunStatus::off_target;
    std::snprintf(r.reason, sizeof r.reason, "off target: %s", off);
  } else if (out.metrics.margin_peak > kMarginWarning) {
    r.status = RunStatus::low_margin;
    std::snprintf(r.reason, sizeof r.reason,
                  "low margin: a sliding loop uses %.0f %% of its actuator's limit in the steady "
                  "window (|u_eq + z| / limit, warning above %.0f %%)",
                  100 * out.metrics.margin_peak, 100 * kMarginWarning);
  }
}

}  // namespace aug::sim

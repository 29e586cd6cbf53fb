// SPDX-License-Identifier: MIT
#pragma once
// The glider's envelope: the region where the model is valid. A run that leaves it is stopped
// (or, on request, flagged and continued) with the time and the reason, instead of writing
// garbage.

#include <cmath>
#include <cstdio>
#include <limits>

#include "aug/model/glider.hpp"
#include "aug/sim/closed_loop.hpp"

namespace aug::sim {

struct EnvelopeLimits {
  double v1_min = 0.0;  ///< the hull must move forward: v1 > v1_min [m/s]
  /// |alpha| bound [rad]: the linear lift / quadratic drag polar is not valid beyond it.
  double alpha_max = 0.35;
  double r_p1_max = std::numeric_limits<double>::infinity();  ///< moving-mass rail |r_p1| [m]
  /// The water column: the glider must stay below the sea surface (z >= 0, depth down positive)
  /// and above the sea floor (z < sea_floor) [m].
  double sea_floor = std::numeric_limits<double>::infinity();

  [[nodiscard]] Status validate() const noexcept {
    if (!std::isfinite(v1_min)) return Error{"v1_min", "must be finite", v1_min};
    if (!(alpha_max > 0)) return Error{"alpha_max", "must be > 0", alpha_max};
    if (!(r_p1_max > 0)) return Error{"r_p1_max", "must be > 0 (inf: no rail)", r_p1_max};
    if (!(sea_floor > 0)) return Error{"sea_floor", "must be > 0 (inf: none)", sea_floor};
    return Ok{};
  }
};

inline EnvelopeCheck check_envelope(const EnvelopeLimits& lim,
                                    const GliderState<double>& x) noexcept {
  // The common case (every sample of a run that stays inside) in one pass: finite (a finite sum
  // needs finite terms), and inside every bound, alpha's by |v3| <= alpha_max v1 as below. Anything
  // else (an overflowing sum too) is decided and named by the exact tests after it.
  const double v1_fast = x[state::v1];
  if (std::isfinite(x.sum()) && v1_fast > lim.v1_min && v1_fast > 0 &&
      std::abs(x[state::v3]) <= lim.alpha_max * v1_fast &&
      std::abs(x[state::r_p1]) <= lim.r_p1_max && x[state::z] >= 0 && x[state::z] < lim.sea_floor)
    return {};
  EnvelopeCheck c;
  for (int i = 0; i < state::size; ++i) {
    if (!std::isfinite(x[i])) {
      c.inside = false;
      std::snprintf(c.reason, sizeof c.reason, "non-finite state (x[%d])", i);
      return c;
    }
  }
  const double v1 = x[state::v1], r_p1 = x[state::r_p1];
  // |v3| <= alpha_max v1 (v1 > 0) implies |alpha| = atan(|v3| / v1) <= atan(alpha_max) <=
  // alpha_max: inside without an atan2 per sample; otherwise alpha decides exactly.
  const bool alpha_surely_inside = v1 > 0 && std::abs(x[state::v3]) <= lim.alpha_max * v1;
  const double alpha = alpha_surely_inside ? 0.0 : GliderModel<double>::alpha(x);
  if (!(v1 > lim.v1_min)) {
    c.inside = false;
    std::snprintf(c.reason, sizeof c.reason, "v1 = %.4g m/s <= %g", v1, lim.v1_min);
  } else if (!alpha_surely_inside && !(std::abs(alpha) <= lim.alpha_max)) {
    c.inside = false;
    std::snprintf(c.reason, sizeof c.reason, "|alpha| = %.4g rad > %g", std::abs(alpha),
                  lim.alpha_max);
  } else if (!(std::abs(r_p1) <= lim.r_p1_max)) {
    c.inside = false;
    std::snprintf(c.reason, sizeof c.reason, "|r_p1| = %.4g m beyond the rail %g", std::abs(r_p1),
                  lim.r_p1_max);
  } else if (!(x[state::z] >= 0)) {
    c.inside = false;
    std::snprintf(c.reason, sizeof c.reason, "surfaced: z = %.4g m above the sea surface",
                  x[state::z]);
  } else if (!(x[state::z] < lim.sea_floor)) {
    c.inside = false;
    std::snprintf(c.reason, sizeof c.reason, "z = %.4g m at the sea floor (%g m)", x[state::z],
                  lim.sea_floor);
  }
  return c;
}

}  // namespace aug::sim

// SPDX-License-Identifier: MIT
#pragma once
// Which steady glides the actuators can hold: a trim (aug/model/trim.hpp) is within reach when its
// moving-mass position is inside the commanded rail and its ballast inside the tank; and the glide
// angles within reach at a speed, scanned over (-90, 90) deg. No allocation: the intervals are a
// fixed array.

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "aug/model/parameters.hpp"
#include "aug/model/trim.hpp"

namespace aug {

/// The actuators' range a trim must lie in.
template <class Scalar>
struct ActuatorReach {
  Scalar r_p1_max = Scalar(0.09);  ///< commanded rail |r_p1| <= r_p1_max [m]
  Scalar m_b_min = Scalar(0);      ///< ballast tank [kg]
  Scalar m_b_max = Scalar(2);
};

/// Whether trim `t` needs the moving mass and the ballast within `a`.
template <class Scalar>
bool within_reach(const Trim<Scalar>& t, const ActuatorReach<Scalar>& a) noexcept {
  return std::abs(t.r_p1) <= a.r_p1_max && t.m_b >= a.m_b_min && t.m_b <= a.m_b_max;
}

/// Whether the glide (xi, V) has a trim of `p` within `a` (false when it has no trim).
template <class Scalar>
bool glide_within_reach(const GliderParameters<Scalar>& p, Scalar xi, Scalar V,
                        const ActuatorReach<Scalar>& a) noexcept {
  const auto t = compute_trim(p, xi, V);
  return t && within_reach(t.value(), a);
}

/// A closed interval of glide angles [rad].
template <class Scalar>
struct AngleInterval {
  Scalar lo = Scalar(0), hi = Scalar(0);
};

/// The glide angles within reach at one speed: up to N intervals, ascending; `truncated` when
/// there were more. `nearest`: the reachable angle nearest to the one asked for (NaN if none).
template <class Scalar, std::size_t N = 16>
struct ReachableAngles {
  std::array<AngleInterval<Scalar>, N> intervals{};
  std::size_t count = 0;
  bool truncated = false;
  Scalar nearest = std::numeric_limits<Scalar>::quiet_NaN();
};

/// The grid of the scan: every 0.05 deg over [-89.5, 89.5] deg (the trim refuses |xi| >= 90 deg).
template <class Scalar>
struct ReachScan {
  static constexpr Scalar deg = Scalar(3.14159265358979323846 / 180.0);
  static constexpr Scalar step = Scalar(0.05) * deg;
  static constexpr Scalar first = Scalar(-89.5) * deg;
  static constexpr Scalar last = Scalar(89.5) * deg;
};

/// Scans the glide angles at speed V for trims of `p` within `a`; `xi` is the angle asked for
/// (for `nearest`). The interval ends are grid points.
template <class Scalar, std::size_t N = 16>
ReachableAngles<Scalar, N> reachable_glide_angles(const GliderParameters<Scalar>& p, Scalar xi,
                                                  Scalar V,
                                                  const ActuatorReach<Scalar>& a) noexcept {
  using Grid = ReachScan<Scalar>;
  ReachableAngles<Scalar, N> r;
  Scalar lo = Scalar(0);
  bool inside = false;
  const auto close = [&](Scalar hi) {
    if (r.count < N)
      r.intervals[r.count++] = {lo, hi};
    else
      r.truncated = true;
  };
  for (Scalar x = Grid::first; x <= Grid::last; x += Grid::step) {
    const bool ok = glide_within_reach(p, x, V, a);
    if (ok && (!std::isfinite(r.nearest) || std::abs(x - xi) < std::abs(r.nearest - xi)))
      r.nearest = x;
    if (ok && !inside) lo = x;
    if (!ok && inside) close(x - Grid::step);
    inside = ok;
  }
  if (inside) close(Grid::last);
  return r;
}

}  // namespace aug

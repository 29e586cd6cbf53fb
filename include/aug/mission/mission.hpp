// SPDX-License-Identifier: MIT
#pragma once
// A mission: the sawtooth a glider flies for hours (docs/scenarios.md [mission]). The inflection
// logic is part of the simulation, not of the controller: on the true depth, a dive at xi_d, V_d
// turns into a climb at xi_c, V_c once z >= z_dive, the climb into the next dive once
// z <= z_climb; after N yos (or a distance over ground) the run ends, optionally after a last
// climb to the surface. At each switch the controllers get the new leg's trim reference (the
// model's trim: what the autopilot knows), its pitch shaped from the current pitch reference.

#include <cmath>
#include <limits>

#include "aug/control/pitch_reference_shaper.hpp"
#include "aug/control/references.hpp"
#include "aug/model/state.hpp"

namespace aug::sim {

enum class Leg { dive = 0, climb = 1, surfacing = 2 };

/// [mission]: the yo rule (angles in rad, depths in m, down positive).
struct MissionSpec {
  bool active = false;
  double dive_glide_angle = 0, dive_speed = 0.3;    ///< xi_d < 0 [rad], V_d [m/s]
  double climb_glide_angle = 0, climb_speed = 0.3;  ///< xi_c > 0 [rad], V_c [m/s]
  double z_dive = 50;                               ///< the dive inflects at z >= z_dive [m]
  double z_climb = 5;                               ///< the climb inflects at z <= z_climb [m]
  long yos = 1;                                     ///< dive + climb pairs
  double max_distance = std::numeric_limits<double>::infinity();  ///< over ground [m]
  bool surface = false;        ///< after the last yo: climb on to the surface
  double surface_depth = 1.0;  ///< [m] the surfacing ends (the run's end) at z <= this
  double transient = 60.0;     ///< [s] after each switch not counted in a leg's glide error
};

/// The trims of the two legs (the model's: theta [rad], m_b [kg]).
struct LegTrims {
  double dive_theta = 0, dive_m_b = 0, climb_theta = 0, climb_m_b = 0;
};

/// The references of a mission, a generator ref(t, x) for sim::simulate (once per sample, in
/// time order). finished() ends the run after the sample it turns true.
class MissionReferences {
 public:
  using Reference = control::GliderReference<double>;
  using Shaper = control::PitchReferenceShaper<double>;

  /// `shaper` null: the pitch reference steps at each switch. The run starts in the dive.
  MissionReferences(const MissionSpec& m, const LegTrims& trims, const Shaper* shaper,
                    double theta0, double sample_time) noexcept
      : m_(m), trims_(trims), shaped_(shaper != nullptr), Ts_(sample_time) {
    if (shaper) shaper_ = *shaper;
    shaper_.reset(theta0);
  }

  Reference operator()(double t, const GliderState<double>& x) noexcept {
    const double z = x[state::z];
    t_ = t;
    if (!started_) {
      x0_ = x[state::x];
      started_ = true;
    }
    switched_ = false;
    if (leg_ == Leg::dive && z >= m_.z_dive) {
      switch_to(Leg::climb, t);
    } else if (leg_ == Leg::climb && z <= m_.z_climb) {
      if (yo_ >= m_.yos) {
        if (m_.surface)
          leg_ = Leg::surfacing;  // same trim: the climb goes on to the surface
        else
          finished_ = complete_ = true;
      } else {
        ++yo_;
        switch_to(Leg::dive, t);
      }
    } else if (leg_ == Leg::surfacing && z <= m_.surface_depth) {
      finished_ = complete_ = true;
    }
    if (!finished_ && std::abs(x[state::x] - x0_) >= m_.max_distance) finished_ = true;
    Reference r;
    const double target = theta_target();
    if (shaped_) {
      r.pitch = shaper_.reference();  // this sample's; then advance to the next sample
      (void)shaper_.step(target, Ts_);
    } else {
      r.pitch.theta_d = target;
    }
    r.buoyancy.m_b_d = leg_ == Leg::dive ? trims_.dive_m_b : trims_.climb_m_b;
    return r;
  }

  bool finished() const noexcept { return finished_; }
  /// Every yo (and the surfacing) flown; false when max_distance cut the mission short.
  bool complete() const noexcept { return complete_; }
  Leg leg() const noexcept { return leg_; }
  long yo() const noexcept { return yo_; }              ///< 1-based
  bool switched() const noexcept { return switched_; }  ///< at this sample
  double switch_time() const noexcept { return t_switch_; }
  /// Within `transient` of an inflection (not at the start, which is in its dive's trim): the
  /// guidance holds its correction while the buoyancy loop steps to the new leg's trim.
  bool in_inflection() const noexcept { return ever_switched_ && t_ - t_switch_ < m_.transient; }
  double theta_target() const noexcept {
    return leg_ == Leg::dive ? trims_.dive_theta : trims_.climb_theta;
  }
  double xi_target() const noexcept {
    return leg_ == Leg::dive ? m_.dive_glide_angle : m_.climb_glide_angle;
  }
  /// The depth at which the current leg ends.
  double z_target() const noexcept {
    return leg_ == Leg::dive ? m_.z_dive : leg_ == Leg::climb ? m_.z_climb : m_.surface_depth;
  }
  const MissionSpec& spec() const noexcept { return m_; }

 private:
  void switch_to(Leg leg, double t) noexcept {
    leg_ = leg;
    switched_ = ever_switched_ = true;
    t_switch_ = t;
  }

  MissionSpec m_;
  LegTrims trims_;
  bool shaped_;
  Shaper shaper_{};
  double Ts_;
  Leg leg_ = Leg::dive;
  long yo_ = 1;
  bool finished_ = false, complete_ = false, switched_ = false, started_ = false;
  bool ever_switched_ = false;
  double t_switch_ = 0, x0_ = 0, t_ = 0;
};

}  // namespace aug::sim

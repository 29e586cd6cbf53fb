// SPDX-License-Identifier: MIT
#pragma once
// The trims a scenario's run flies by, computed once per run, and the manoeuvre (start state and
// references) they give.

#include <string>

#include "aug/core/error_message.hpp"
#include "aug/model/trim.hpp"
#include "aug/scenario/scenario.hpp"

namespace aug::sim {

/// The trims a run flies by, each computed once per run. The start is the plant's trim (the
/// vehicle starts in steady flight through the water); everything the autopilot computes (its
/// references, the outer law's design, the EKF) uses the model's, the model it knows. The
/// cascades' `nominal` is this model (the reader and aug_mc set it so).
struct RunTrims {
  Trim<double> start{};      ///< the plant's trim of [initial]
  Trim<double> reference{};  ///< the model's trim of [reference]
  /// The model's trim of [initial] (what an EKF starts from), or why only the plant has one.
  Result<Trim<double>> believed = Error{"initial", "not computed", 0.0};
  Trim<double> dive{}, climb{};  ///< a mission's legs, the model's (else the reference's)

  /// The trims, or a Failure naming the glide ([initial], [reference], the mission's legs) that
  /// has none (the reader has checked the shipped and read files).
  static Expected<RunTrims> of(const Scenario& sc) {
    RunTrims t;
    const auto get = [](Trim<double>& out, const GliderParameters<double>& p, double xi, double V,
                        const char* what) {
      const auto trim = compute_trim(p, xi, V);
      if (trim) out = trim.value();
      return trim ? std::string() : what + to_message(trim.error());
    };
    std::string why = get(t.start, sc.plant, sc.initial.glide_angle, sc.initial.speed, "initial: ");
    if (why.empty())
      why = get(t.reference, sc.model, sc.reference.glide_angle, sc.reference.speed, "reference: ");
    t.believed = compute_trim(sc.model, sc.initial.glide_angle, sc.initial.speed);
    t.dive = t.climb = t.reference;
    if (sc.mission.active && why.empty()) {
      const MissionSpec& ms = sc.mission;
      why = get(t.dive, sc.model, ms.dive_glide_angle, ms.dive_speed, "mission: dive: ");
      if (why.empty())
        why = get(t.climb, sc.model, ms.climb_glide_angle, ms.climb_speed, "mission: climb: ");
    }
    if (!why.empty()) return Failure{why};
    return t;
  }
};

/// The start state and references of a scenario, and the trims they come from.
struct Manoeuvre {
  GliderState<double> x0 = GliderState<double>::Zero();
  control::GliderReference<double> ref{};
  RunTrims trims{};
};

/// The start state is the plant's trim at the initial depth, the references the model's trim.
inline Manoeuvre manoeuvre(const Scenario& sc, const RunTrims& trims) {
  Manoeuvre m;
  m.trims = trims;
  m.x0 = trims.start.state();
  m.x0[state::z] = sc.initial_depth;
  // In moving water the trim is flown through the water: over ground the water's velocity adds.
  const WaterVelocity<double> w =
      sc.loop.ocean.moving()
          ? Ocean::in_body(sc.loop.ocean.motion(0.0, m.x0[state::x], m.x0[state::z]),
                           m.x0[state::theta])
          : WaterVelocity<double>{};
  m.x0[state::v1] += w.u1;
  m.x0[state::v3] += w.u3;
  m.ref.pitch.theta_d = trims.reference.theta;
  m.ref.buoyancy.m_b_d = trims.reference.m_b;
  return m;
}

}  // namespace aug::sim

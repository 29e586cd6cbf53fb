// SPDX-License-Identifier: MIT
#pragma once
// A scenario as data: where the glide starts, what it is asked to do, the world it flies in and
// the controllers to compare (read from data/scenarios/*.toml by the apps).

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/pitch_reference_shaper.hpp"
#include "aug/control/single_loop_controller.hpp"
#include "aug/control/vertical_speed_guidance.hpp"
#include "aug/mission/energy.hpp"
#include "aug/mission/mission.hpp"
#include "aug/model/trim.hpp"
#include "aug/sim/cvode_options.hpp"
#include "aug/world/glider_plant.hpp"

namespace aug::sim {

enum class Integrator { rk4, cvode };

/// Where the controller's full state comes from: the sensors as they are, or an EKF.
enum class Estimator { none, ekf };

/// A steady glide named by its glide angle and speed.
struct GlideSpec {
  double glide_angle = 0;  ///< xi [rad]
  double speed = 0.3;      ///< V [m/s]
};

/// The cascade commands the moving mass within this fraction of its rail (it overshoots its
/// filtered reference slightly); a reference trim beyond it is out of reach.
constexpr double kCommandRailFraction = 0.9;

/// Which pitch structure flies: the paper's single loop or the cascade (docs/cascade.md).
enum class Structure { cascade, paper };

/// One controller of the paper's single-loop structure, by name.
struct SingleLoopSpec {
  std::string name;  ///< e.g. "stw", "vgstw": the trace is <scenario>_<name>.csv
  control::SingleLoopParams<double> params{};  ///< [controllers.<name>]: the paper's law
};

/// One controller of the cascade structure, by name.
struct CascadeSpec {
  std::string name;
  control::CascadeParams<double> params{};  ///< [cascade.<name>]
  /// outer_law = lqi or sliding: the weights of [cascade.<name>.lqi] and the gains of
  /// [cascade.<name>.sliding]; the rest of the design (T, trim, model, filter, rail) is the
  /// run's, in design_outer_law(). q_theta 0: lqi_q_theta(T).
  control::DiscreteSlidingDesign outer_design = [] {
    control::DiscreteSlidingDesign d;
    d.lqi.q_theta = 0;
    return d;
  }();
  /// outer_law = lqi or sliding: hand over to the holding law designed for the sensors' declared
  /// noise once the reference has arrived ([cascade.<name>.lqi] holding).
  bool holding = true;
  /// buoyancy law = volume: the hysteresis the file gives [kg]; NaN: pump_hysteresis() of the
  /// run's ballast sensor.
  double pump_hysteresis = std::numeric_limits<double>::quiet_NaN();
  /// This cascade's own outer sample time [s] ([cascade.<name>] outer_sample_time), so laws of
  /// different cycles fly one world side by side; 0: the scenario's outer_sample_time.
  double outer_sample_time = 0;
};

/// The default pitch weight of the outer LQI at sample time T [1/rad^2]: 1e3 T^(5/3) (T in s),
/// through the weights validated at 0.25, 1 and 4 s (1e2, 1e3, 1e4; docs/autopilot-rate.md):
/// a slower autopilot needs a stiffer pitch weight to settle in a few of its cycles.
inline double lqi_q_theta(double T) {
  return 1e3 * std::pow(T, 5.0 / 3.0);
}

/// The default recording interval of a trace [s] (10 Hz: a glider's fastest motion, the pitch
/// transient, takes seconds).
inline constexpr double kRecordInterval = 0.1;

/// The trace's thinning for a run at `sample_time`: `thin` when it is > 0, else the samples of
/// one kRecordInterval (at least 1).
inline int recording_thin(double sample_time, int thin) {
  if (thin > 0) return thin;
  const double n = kRecordInterval / sample_time;
  return n >= 1e6 ? 1000000 : (n > 1.5 ? int(n + 0.5) : 1);
}

struct Scenario {
  std::string name;
  std::string description;
  /// Write every thin-th trace row unless aug_sim's --thin says otherwise; 0 (the default):
  /// every kRecordInterval of simulated time (recording_thin). A full-rate trace of a 600 s run
  /// at 1 ms is ~470 MB; the metrics always use every sample.
  int thin = 0;
  GlideSpec initial{};       ///< the run starts in this trim of the plant (steady flight)
  double initial_depth = 0;  ///< ... at this depth z [m], down positive
  GlideSpec reference{};     ///< references (theta_d, m_b_d): this trim of the model, from t = 0
  bool reference_clipped = false;  ///< the asked-for trim was beyond reach: the nearest is flown
  /// theta_d(t) shaped from the initial to the reference pitch (else a step at t = 0).
  bool shape_pitch = true;
  control::PitchReferenceShaperParams<double> shaping{};
  GliderParameters<double> plant{};  ///< the simulated glider ([plant]; events change it)
  /// The controllers' nominal model ([model]; every controller's params carry this copy): the
  /// references are its trim, since the autopilot knows only its model. Equal to the plant
  /// unless the scenario says otherwise.
  GliderParameters<double> model{};
  ClosedLoopOptions loop{};
  /// The cascade's outer (pitch and buoyancy) sample time [s]; 0: loop.sample_time (single
  /// rate). A whole multiple of loop.sample_time (outer_decimation()).
  double outer_sample_time = 0;
  Integrator integrator = Integrator::rk4;
  Estimator estimator = Estimator::none;
  CvodeOptions cvode{};
  Structure structure = Structure::cascade;
  /// A completed single manoeuvre whose mean |theta - theta_target| over the last 10 s exceeds
  /// this, or that never settled, ends off_target [rad] (pitch_tolerance_deg; 0.1 deg).
  double pitch_tolerance = 0.1 * 3.14159265358979323846 / 180;
  /// [stall]: a completed run is flagged stalled (V_ref: the reference trim's speed).
  double stall_speed_fraction = 0.5;
  double stall_time = 30.0;  ///< [s]
  /// [guidance]: vertical-speed guidance on the ballast reference (off unless given).
  bool guided = false;
  control::VerticalSpeedGuidanceParams<double> guidance{};
  /// [mission]: a sawtooth of yos instead of the single [reference] manoeuvre (inactive unless
  /// given); the reference above is then its dive leg.
  MissionSpec mission{};
  EnergyModel energy{};                      ///< [energy]: the consumers' parameters
  std::vector<SingleLoopSpec> single_loops;  ///< the paper's single loop, by name
  std::vector<CascadeSpec> cascades;         ///< the cascade, by name

  /// Names of the controllers of the structure that flies, in file order.
  std::vector<std::string> controller_names() const {
    std::vector<std::string> names;
    if (structure == Structure::paper)
      for (const auto& c : single_loops)
        names.push_back(c.name);
    else
      for (const auto& c : cascades)
        names.push_back(c.name);
    return names;
  }
};

/// Samples of Ts per outer sample To: a whole number >= 1 within 1e-9 relative, else an Error
/// naming outer_sample_time.
inline Result<int> outer_decimation(double To, double Ts) noexcept {
  const double n = std::round(To / Ts);
  if (!(std::isfinite(To) && n >= 1 && n <= 1e9 && std::abs(n * Ts - To) <= 1e-9 * To))
    return Error{"outer_sample_time", "must be a whole multiple >= 1 of sample_time", To};
  return int(n);
}

/// The outer sample time cascade `spec` flies at [s] (nullptr: the scenario's): its own, else
/// the scenario's outer_sample_time, else the sample time.
inline double outer_sample_time(const Scenario& sc, const CascadeSpec* spec = nullptr) noexcept {
  if (spec && spec->outer_sample_time > 0) return spec->outer_sample_time;
  return sc.outer_sample_time > 0 ? sc.outer_sample_time : sc.loop.sample_time;
}

/// The cascade's updates per outer sample (outer_sample_time() / sample_time).
inline Result<int> outer_decimation(const Scenario& sc,
                                    const CascadeSpec* spec = nullptr) noexcept {
  return outer_decimation(outer_sample_time(sc, spec), sc.loop.sample_time);
}

}  // namespace aug::sim

// SPDX-License-Identifier: MIT
#pragma once
// The top-level keys (plant_type, thin, pitch_tolerance_deg, duration, sample times, mode,
// integrator, rk4_substeps), [cvode], and the checks of the whole loop once every section is read.

#include <limits>

#include "../toml_section.hpp"
#include "aug/scenario/scenario.hpp"
#include "keys.hpp"

namespace aug::apps::scenario {

/// The most RK4 substeps per sample a scenario may ask for (rk4_substeps).
inline constexpr long kMaxRk4Substeps = 1000;

inline void read_loop(Section& top, sim::Scenario& sc) {
  sc.description = top.text("description", "");
  // The plant aug_sim flies the file with (apps/sim_main.hpp); this reader is the glider's.
  if (const std::string p = top.text("plant_type", "glider"); p != "glider")
    top.fail("plant_type", "the glider's reader reads only \"glider\" files, got '" + p + "'");
  if (top.has("thin")) sc.thin = static_cast<int>(top.whole("thin", 1, 1, 1000000));
  if (top.has("pitch_tolerance_deg")) {
    const double tol = top.positive("pitch_tolerance_deg", 0.1);
    if (!(tol < 90)) top.fail("pitch_tolerance_deg", "must lie in (0, 90) [deg]");
    sc.pitch_tolerance = tol * kDeg;
  }
  auto& loop = sc.loop;
  top.read_all(kLoopKeys, sc);
  // The cascade's outer (pitch, buoyancy) sample time: a whole multiple of sample_time; absent:
  // 0, the sample time (also when --sample-time changes it).
  if (top.has("outer_sample_time")) sc.outer_sample_time = top.positive("outer_sample_time", 0);
  if (const Result<int> n = sim::outer_decimation(sc); !n)
    top.fail("outer_sample_time", "must be a whole multiple >= 1 of sample_time (" +
                                      Section::shortest(loop.sample_time) + " s), got " +
                                      Section::shortest(sc.outer_sample_time) + " s");
  loop.mode = top.choice("mode", sim::Mode::sampled);
  sc.integrator = top.choice("integrator", sim::Integrator::rk4);
  // At most kMaxRk4Substeps: more takes hours per run; a finer control needs a lower sample_time.
  loop.rk4_substeps = int(top.whole("rk4_substeps", 1, 1, kMaxRk4Substeps));
}

inline void read_cvode(Section c, sim::CvodeOptions& o) {
  o.method = c.choice("method", sim::CvodeMethod::bdf);
  c.read(row_of_key(kCvodeKeys, "rtol"), o);
  c.read(row_of_key(kCvodeKeys, "atol"), o);
  o.max_steps = c.whole("max_steps", o.max_steps, 1, std::numeric_limits<long>::max());
  c.read(row_of_key(kCvodeKeys, "max_step"), o);
  o.iteration = c.choice("iteration", o.iteration);
  o.max_order = int(c.whole("max_order", o.max_order, 0, 12));
  o.jacobian_reuse = int(c.whole("jacobian_reuse", o.jacobian_reuse, 0, 1000000));
  c.read(row_of_key(kCvodeKeys, "initial_step"), o);
  if (const Status st = sim::validate(o); !st) c.fail(st.error(), kCvodeKeys);
  c.done();
}

/// The loop as a whole: its validation, and what needs the sampled mode or the cascade.
inline void check_loop(Section& top, const sim::Scenario& sc, const Actuators& act) {
  const auto& loop = sc.loop;
  if (act.servo && sc.structure != sim::Structure::cascade)
    top.section("actuators")
        .fail("model",
              "\"servo\" needs structure = \"cascade\" (the paper's law commands no position)");
  if (act.servo && loop.mode != sim::Mode::sampled)
    top.section("actuators")
        .fail("model", "\"servo\" needs the sampled mode (drives act per sample)");
  if (const Status st = loop.validate(); !st) {
    // Every section's values were checked as it was read; what is left is the loop's own.
    if (row_of_field(kEnvelopeKeys, st.error().field))
      top.section("envelope").fail(st.error(), kEnvelopeKeys);
    if (row_of_field(kDisturbanceKeys, st.error().field))
      top.section("disturbance").fail(st.error(), kDisturbanceKeys);
    top.fail(st.error(), kLoopKeys);
  }
  if (loop.mode == sim::Mode::continuous && sc.guided)
    top.fail("mode", "[guidance] needs the sampled mode (it runs once per control sample)");
  if (loop.mode == sim::Mode::continuous &&
      (!loop.sensors.exact() || sc.estimator != sim::Estimator::none))
    top.fail("mode",
             "sensors and estimators need the sampled mode (a continuous controller has "
             "no samples)");
}

}  // namespace aug::apps::scenario

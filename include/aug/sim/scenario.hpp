#pragma once
// A scenario as data: where the glide starts, what it is asked to do, the world it flies in and
// the controllers to compare (read from data/scenarios/*.toml by the apps).

#include <string>
#include <vector>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/single_loop_controller.hpp"
#include "aug/model/trim.hpp"
#include "aug/sim/closed_loop.hpp"
#include "aug/sim/cvode_options.hpp"

namespace aug::sim {

enum class Integrator { rk4, cvode };

/// A steady glide named by its glide angle and speed.
struct GlideSpec {
  double glide_angle = 0;  ///< xi [rad]
  double speed = 0.3;      ///< V [m/s]
};

/// Which pitch structure flies: the paper's single loop or the cascade (docs/cascade.md).
enum class Structure { cascade, paper };

struct ControllerSpec {
  std::string name;  ///< e.g. "stw", "vgstw": the trace is <scenario>_<name>.csv
  control::SingleLoopParams<double> params{};  ///< [controllers.<name>]: the paper's law
};

struct CascadeSpec {
  std::string name;
  control::CascadeParams<double> params{};  ///< [cascade.<name>]
};

struct Scenario {
  std::string name;
  std::string description;
  GlideSpec initial{};               ///< the run starts in this trim
  GlideSpec reference{};             ///< references (theta_d, m_b_d) of this trim from t = 0
  GliderParameters<double> plant{};  ///< the simulated glider (controllers keep their own copy)
  ClosedLoopOptions loop{};
  Integrator integrator = Integrator::rk4;
  CvodeOptions cvode{};
  Structure structure = Structure::cascade;
  std::vector<ControllerSpec> controllers;  ///< the paper's single loop, by name
  std::vector<CascadeSpec> cascades;        ///< the cascade, by name
};

}  // namespace aug::sim

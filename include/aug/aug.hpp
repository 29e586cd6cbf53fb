// SPDX-License-Identifier: MIT
#pragma once
// Umbrella header: the embedded-grade core (model, control and estimation). Eigen + standard
// library only, no heap, no exceptions in update(). The simulation layer (aug/sim/...) and the host
// helpers (aug/core/error_message.hpp) are included separately.

#include "aug/control/buoyancy_controller.hpp"
#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_params.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/control/command_filter.hpp"
#include "aug/control/control_sample.hpp"
#include "aug/control/paper_gains.hpp"
#include "aug/control/pitch_controller.hpp"
#include "aug/control/references.hpp"
#include "aug/control/single_loop_controller.hpp"
#include "aug/core/result.hpp"
#include "aug/estimation/glider_ekf.hpp"
#include "aug/model/glider.hpp"
#include "aug/model/linearize.hpp"
#include "aug/model/parameters.hpp"
#include "aug/model/state.hpp"
#include "aug/model/trim.hpp"
#include "aug/version.hpp"

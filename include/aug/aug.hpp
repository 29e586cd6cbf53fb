#pragma once
// Umbrella header: the embedded-grade core (model and control). Eigen + standard library only.
// The simulation layer (aug/sim/...) and host helpers (aug/core/error_message.hpp) are separate.

#include "aug/core/result.hpp"
#include "aug/model/glider.hpp"
#include "aug/model/parameters.hpp"
#include "aug/model/state.hpp"
#include "aug/model/trim.hpp"
#include "aug/version.hpp"

// SPDX-License-Identifier: MIT
#pragma once

#define AUG_VERSION_MAJOR 0
#define AUG_VERSION_MINOR 1
#define AUG_VERSION_PATCH 0
#define AUG_VERSION_STRING "0.1.0"

#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Reformat every C/C++ source of the project in place with clang-format 14 (.clang-format).
set -euo pipefail
cd "$(dirname "$0")/.."
cf=$(command -v clang-format-14 || command -v clang-format)
git ls-files --cached --others --exclude-standard -- 'include/*.hpp' 'include/*.h' 'apps/*.cpp' \
  'apps/*.hpp' 'tests/*.cpp' 'tests/*.hpp' 'tests/*.c' 'bench/*.cpp' 'bench/*.hpp' \
  'capi/*.cpp' 'capi/*.h' 'tests/*.h' | xargs -r "$cf" --style=file -i

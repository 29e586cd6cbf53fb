#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set up and run the main job: install missing packages, build, run every shipped scenario with
# the default (cascade) structure into out/, reproduce the paper's single-loop law into out/paper/
# (it leaves the envelope, as documented), and draw the figures of both.
# Usage: scripts/run.sh [aug_sim options, e.g. --integrator cvode]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)

bash scripts/install-deps.sh --plots
. scripts/python.sh  # after the packages: it checks for matplotlib
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs" --target aug_sim aug_trim

echo "== cascade structure (default): out/"
./build/apps/aug_sim --scenario all --out out "$@"

echo "== the paper's single-loop law (sign corrected), for comparison: out/paper/"
set +e
./build/apps/aug_sim --scenario nominal --scenario disturbance --scenario parameter_variation \
  --structure paper --pitch-reference step --out out/paper "$@"
rc=$?
set -e
if [ "$rc" -eq 1 ]; then
  echo "(exit 1 expected: the paper's law leaves the envelope; see README 'Results')"
elif [ "$rc" -ne 0 ]; then
  exit "$rc"
fi

"$PY" tools/plot_traces.py out >/dev/null
"$PY" tools/plot_traces.py out/paper >/dev/null
echo "traces: out/*.csv, out/paper/*.csv; metrics: out/metrics.csv, out/paper/metrics.csv"
echo "figures: out/figures/, out/paper/figures/"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Reproduces every number in docs/results.md: the paper's Monte Carlo test sets (tables 3-6)
# under its conditions, with GNSS Doppler velocity, under the realistic GNSS scenario, the
# calibration effect (figures 3-4) and the GNSS-outage test (tables 9-11). About 25 minutes on
# 2 cores. Results (JSON, markdown tables, CSV, PNG plots) go to out/paper/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
navsim="${NAVD_BUILD_DIR:-$root/build}/sim/navsim"
out="${1:-$root/out/paper}"
runs="${RUNS:-100}"
threads="${THREADS:-$(nproc)}"
mkdir -p "$out"
mc() { local name=$1; shift; echo "== montecarlo $name"; "$navsim" montecarlo --runs "$runs" --threads "$threads" --quiet --out "$out/$name" "$@"; }
# The paper's conditions (default.toml: its filter knows the simulated lever arm exactly).
paper=(--scenario "$root/config/sim/default.toml")
mc set1 --set 1 "${paper[@]}"
mc set2 --set 2 "${paper[@]}"
mc set1-gnss-velocity --set 1 --gnss-velocity on "${paper[@]}"
mc set2-gnss-velocity --set 2 --gnss-velocity on "${paper[@]}"
mc set1-realistic-gnss --set 1 --scenario "$root/config/sim/realistic-gnss.toml"
echo "== calibration-effect"; "$navsim" calibration-effect --out "$out/calibration-effect" > "$out/calibration-effect.json"
echo "== outage"; "$navsim" outage --out "$out/outage" > "$out/outage.json"
echo "== validation leg"; "$navsim" outage --scenario "$root/config/sim/validation-leg.toml" --out "$out/validation-leg" > "$out/validation-leg.json"
echo "results in $out"

#!/usr/bin/env bash
# The README's main job. Until the daemon exists (a later issue), it runs the best end-to-end
# thing navd has: a DVL self-calibration on the paper's TRAJ03 figure-eight in the built-in
# simulator, through the very navigation core the daemon will run, and shows the result and plots.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
build="${NAVD_BUILD_DIR:-$root/build}"
out="${NAVD_OUT_DIR:-$root/out/traj03}"
mkdir -p "$out"
# True mounting as the paper measured at sea (table 8): (0.69, -2.19, 1.36) deg and 5.4 %.
"$build/sim/navsim" run --trajectory traj03 --seed 7 --misalignment-deg 0.69,-2.19,1.36 --scale-factor 0.054 --plot "$out" "$@"
echo
echo "plots and history written to $out"

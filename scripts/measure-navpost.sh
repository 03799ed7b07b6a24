#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Monte Carlo of navpost smooth against the simulator's truth (docs/results.md, "Post-mission
# smoothing (navpost)"): for each seed, navsim export --wire -> a navd recording
# (post_wire_recording, as tests/post/navpost_e2e_test.cpp writes one) -> navpost smooth ->
# scripts/navpost_mc_eval.py. Two sets:
#   eight:  traj03 (the figure-eight, 1630 s) with GNSS and GNSS velocity, the true DVL
#           calibration drawn from the filter's prior (1 deg, k 0.005): consistency, calibration;
#   outage: traj03 stretched to 6000 m (4000 s) with a 20-minute GNSS outage from 1400 s, after
#           the calibration converged;
#   outage-early: the same with the outage from 200 s, while the calibration is still coarse;
#   eight2: traj03x2 (traj03's eight, an hour of survey lines, the eight again; 6830 s) with GNSS
#           throughout: the calibration from both eights against the forward filter's at the end
#           of the first (1600 s), and the smoothed survey between them (1600-5200 s);
#   eight2-dark: the same with GNSS withheld for the survey's hour;
#   eight2-live: eight2's runs (the same seeds and true calibrations) also replayed by navd with a
#           calibration session from 1 s accepted when it converges (post_live_calibration_recording,
#           one replay to find the convergence, one with the accept): navd's live calibration,
#           held from the accept on, against navpost's from the whole recording.
#   scripts/measure-navpost.sh [BUILD_DIR] [RUNS] [WORK_DIR] [SETS (default "eight outage outage-early")]
#   (eight2 and eight2-dark are not in the default: ~4x the eight's time per run)
set -euo pipefail
build="${1:-build}"
runs="${2:-20}"
work="${3:-$(mktemp -d /tmp/navpost-mc.XXXXXX)}"
sets="${4:-eight outage outage-early}"
here="$(cd "$(dirname "$0")" && pwd)"
navsim="$build/sim/navsim" navpost="$build/post/navpost" rec="$build/tests/post/post_wire_recording"
navd="$build/daemon/app/navd" live_rec="$build/tests/post/post_live_calibration_recording"
for exe in "$navsim" "$navpost" "$rec"; do
  [[ -x "$exe" ]] || { echo "measure-navpost: no $exe (build navsim navpost post_wire_recording)" >&2; exit 1; }
done
if [[ " $sets " == *" eight2-live "* ]]; then
  for exe in "$navd" "$live_rec"; do
    [[ -x "$exe" ]] || { echo "measure-navpost: no $exe (build navd post_live_calibration_recording)" >&2; exit 1; }
  done
fi
mkdir -p "$work"
gap_s=1200
declare -A gap_start_s=([outage]=1400 [outage-early]=200)
# traj03x2's phases (sim/builtin_trajectories.cpp): traj03 lasts 1630 s with 30 s of stop, the
# survey 3600 s.
first_eight_end_s=1600 survey_end_s=5200
declare -A trajectory=([eight2]=traj03x2 [eight2-dark]=traj03x2 [eight2-live]=traj03x2)
declare -A draw_as=([eight2-live]=eight2)  # the same true calibrations as eight2's runs

one() {  # set seed extra-export-args...
  local set="$1" seed="$2"; shift 2
  local d="$work/$set-$seed"
  # The true calibration, drawn from the prior the recording's start marker declares.
  local draw="${draw_as[$set]:-$set}"
  read -r a b g k < <(python3 -c "import random; r = random.Random($seed * 7919 + ${#draw}); print(*(round(r.gauss(0, 1.0), 4) for _ in range(3)), round(r.gauss(0, 0.005), 6))")
  rm -rf "$d"
  "$navsim" export --trajectory "${trajectory[$set]:-traj03}" --seed "$seed" --gnss-velocity on --wire --misalignment-deg "$a" "$b" "$g" \
    --scale-factor "$k" --out "$d/streams" "$@" >"$d.export.log" 2>&1
  "$rec" "$d/streams" "$d/log" >/dev/null
  "$navpost" smooth "$d/log" --out "$d/out" --quiet >"$d.navpost.log"
  local gap=()
  case "$set" in
    outage*) gap=(--gap "${gap_start_s[$set]},$gap_s") ;;
    eight2-live)
      # navd live: the session's convergence from a first replay, then the accept 1 s after it
      # (started_t_s is on navd's time base: the recording's monotonic origin is 1000 s).
      "$live_rec" "$d/streams" "$d/live-find" 1 >/dev/null
      "$navd" --replay "$d/live-find" --speed max --json-out "$d/live-find.json" 2>"$d.live-find.log"
      local accept_s
      accept_s=$(python3 -c "import json, sys; c = json.load(open('$d/live-find.json'))['final']['calibration']
sys.exit('measure-navpost: the live calibration did not converge') if c['convergence_time_s'] < 0 else print(round(c['started_t_s'] - 1000 + c['convergence_time_s'] + 1, 3))")
      "$live_rec" "$d/streams" "$d/live" 1 "$accept_s" >/dev/null
      "$navd" --replay "$d/live" --speed max --json-out "$d/live.json" 2>"$d.live.log"
      rm -rf "$d/live-find" "$d/live"
      gap=(--first-eight-end "$first_eight_end_s" --survey "$first_eight_end_s,$survey_end_s"
           --live "$d/live.json" --live-accept-s "$accept_s") ;;
    eight2) gap=(--first-eight-end "$first_eight_end_s" --survey "$first_eight_end_s,$survey_end_s") ;;
    eight2-dark) gap=(--first-eight-end "$first_eight_end_s" --survey "$first_eight_end_s,$survey_end_s"
                      --gap "$first_eight_end_s,$((survey_end_s - first_eight_end_s))") ;;
  esac
  python3 "$here/navpost_mc_eval.py" "$d/out" "$d/streams/truth.csv" "$a" "$b" "$g" "$k" "${gap[@]}" >>"$work/$set.jsonl"
  rm -rf "$d/log" "$d/streams"  # ~30 MB of truth and bytes per run; the JSON line keeps the scores
}

for set in $sets; do
  : >"$work/$set.jsonl"
  for ((seed = 1; seed <= runs; ++seed)); do
    if [[ "$set" == eight || "$set" == eight2 || "$set" == eight2-live ]]; then
      one "$set" "$seed"
    elif [[ "$set" == eight2-dark ]]; then
      one "$set" "$seed" --gnss-outage "$first_eight_end_s,$((survey_end_s - first_eight_end_s))"
    else
      one "$set" "$seed" --length-m 6000 --gnss-outage "${gap_start_s[$set]},$gap_s"
    fi
    echo "measure-navpost: $set seed $seed done" >&2
  done
done
python3 "$here/navpost_mc_eval.py" --aggregate $(for set in $sets; do echo "$work/$set.jsonl"; done)
echo "measure-navpost: runs in $work" >&2

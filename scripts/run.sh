#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The README's main job: the whole system on a simulated vehicle. `navsim emulate` plays the
# paper's TRAJ03 figure-eight with the sea-trial DVL mounting over real ptys, a TCP DVL server and
# a simulated PPS, with a real vehicle's sensor errors (config/sim/realistic.toml: DVL latency
# unknown to navd, correlated DVL errors, a lever-arm survey error, time-correlated GNSS); navd aligns itself (moored in waves), the calibration is started through the
# control socket, the pilot watches navtui (when this runs in a terminal) or progress lines, and
# at the end the calibration is accepted and true, old and new values are printed.
#   scripts/run.sh              the system (about 4 minutes)
#   scripts/run.sh --sim-only   the navigation core alone in the simulator (navsim run), with plots
# Environment: NAVD_SPEED (default 10: the manoeuvre in about 3 minutes), NAVD_RUN_DIR, NAVD_NO_TUI=1.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# Only what this job runs, not the tests and benchmarks (scripts/test.sh builds everything).
"$root/scripts/build.sh" navd navctl navtui navsim
build="${NAVD_BUILD_DIR:-$root/build}"

# True mounting as the paper measured at sea (table 8): (0.69, -2.19, 1.36) deg and 5.4 %.
mounting=(--misalignment-deg 0.69,-2.19,1.36 --scale-factor 0.054)

if [[ "${1:-}" == "--sim-only" ]]; then
  shift
  out="${NAVD_OUT_DIR:-$root/out/traj03}"
  mkdir -p "$out"
  "$build/sim/navsim" run --trajectory traj03 --seed 7 "${mounting[@]}" --plot "$out" "$@"
  echo
  echo "plots and history written to $out"
  exit 0
fi

speed="${NAVD_SPEED:-10}"
run="${NAVD_RUN_DIR:-$root/out/run}"
rm -rf "$run"
mkdir -p "$run"
navctl=("$build/daemon/navctl/navctl" --socket "$run/navd.sock")
emu_pid="" navd_pid=""
cleanup() {
  trap - EXIT INT TERM
  [[ -n "$navd_pid" ]] && kill -TERM "$navd_pid" 2>/dev/null && wait "$navd_pid" 2>/dev/null || true
  [[ -n "$emu_pid" ]] && kill -TERM "$emu_pid" 2>/dev/null && wait "$emu_pid" 2>/dev/null || true
}
trap cleanup EXIT
trap 'echo; echo "interrupted: stopping navd and the emulator"; exit 130' INT TERM

"$build/sim/navsim" emulate --trajectory traj03 --seed 7 "${mounting[@]}" --speed "$speed" --run-dir "$run" \
  --nmea-port 0 --dvl-port 0 --pps-port 0 --hold-after-s 600 >"$run/emulate.out" 2>"$run/emulate.log" &
emu_pid=$!
for _ in $(seq 1 200); do [[ -s "$run/navd.toml" ]] && break; sleep 0.1; done
[[ -s "$run/navd.toml" ]] || { echo "the emulator did not start: see $run/emulate.log" >&2; exit 1; }
"$build/daemon/app/navd" --config "$run/navd.toml" 2>"$run/navd.log" &
navd_pid=$!
for _ in $(seq 1 100); do [[ -S "$run/navd.sock" ]] && break; sleep 0.1; done

status() { "${navctl[@]}" status --json 2>/dev/null || true; }
field() { grep -o "\"$1\":\"[^\"]*\"" | head -n1 | cut -d'"' -f4; }
number() { grep -o "\"$1\":[-0-9.eE+]*" | head -n1 | cut -d: -f2 || true; }
echo "simulated vehicle at ${speed}x real time in $run; navd is aligning (moored in waves)..."
# Polled every 0.2 s of wall time, so the alignment time below is the first status seen navigating.
aligned=""
until [[ "$aligned" == *'"mode":"navigating"'* ]]; do
  kill -0 "$navd_pid" 2>/dev/null || { echo "navd stopped: see $run/navd.log" >&2; exit 1; }
  sleep 0.2
  aligned=$(status)
done

# Alignment report: navd's uptime (simulated s since its start) when it first navigated, and its
# heading error against the truth row nearest to that status's UTC (truth.csv's t_s is UTC -
# 2026-01-01T00:00:00Z, sim/wire_export.hpp), with the heading sigma navd claims.
align_s=$(number uptime_s <<<"$aligned")
heading_deg=$(number heading_deg <<<"$aligned")
sigma_heading_deg=$(grep -o '"sigma_attitude_deg":\[[^]]*\]' <<<"$aligned" | tr -d '[]' | cut -d, -f3 || true)
utc=$(field utc <<<"$aligned" || true)
truth_yaw() {  # the nearest row once the emulator has written past t (empty until then)
  awk -F, -v t="$1" 'NR > 1 { d = $1 - t; if (d < 0) d = -d; if (best == "" || d < best) { best = d; yaw = $10 }
                      if ($1 > t) past = 1 } END { if (past) print yaw }' "$run/truth.csv"
}
yaw=""
if [[ -n "$utc" ]]; then
  truth_t_s=$(awk -v u="$(date -u -d "$utc" +%s.%N)" -v e="$(date -u -d 2026-01-01T00:00:00Z +%s)" \
    'BEGIN { printf "%.3f", u - e }')
  for _ in $(seq 1 50); do yaw=$(truth_yaw "$truth_t_s"); [[ -n "$yaw" ]] && break; sleep 0.1; done
fi
printf 'aligned after %.1f s (simulated, navd start to navigating, first status seen)\n' "$align_s"
if [[ -n "$yaw" && -n "$heading_deg" && -n "$sigma_heading_deg" ]]; then
  awk -v h="$heading_deg" -v y="$yaw" -v s="$sigma_heading_deg" 'BEGIN {
    e = h - y; while (e > 180) e -= 360; while (e <= -180) e += 360
    printf "heading at alignment: %.3f deg, truth %.3f deg, error %+.3f deg; navd sigma %.3f deg (%.1f sigma)\n",
           h, y, e, s, (e < 0 ? -e : e) / s }'
else
  echo "heading at alignment: no truth row or no heading in the status (utc $utc)" >&2
fi
"${navctl[@]}" calibration start >/dev/null
echo "aligned; calibration started: drive the figure-eight (the emulator does)"

converged() { status | grep -q '"state":"converged"'; }
if [[ -t 1 && -z "${NAVD_NO_TUI:-}" && -x "$build/tui/navtui" ]]; then
  # The pilot's view. A watcher closes it once the calibration has converged (or press q).
  ( until converged; do sleep 2; kill -0 "$navd_pid" 2>/dev/null || exit 0; done; sleep 5
    pkill -TERM -f "navtui --socket $run/navd.sock" ) &
  "$build/tui/navtui" --socket "$run/navd.sock" || true
else
  while ! converged; do
    kill -0 "$emu_pid" 2>/dev/null || break
    "${navctl[@]}" status 2>/dev/null | sed -n 's/^\(mode\|calibration\|  alpha\|  beta\|  gamma\|  k \).*/&/p' | tr -s ' ' | paste -sd'|' -
    sleep 5
  done
fi

echo
if ! converged; then
  s=$(status)
  echo "the calibration did not converge: $(echo "$s" | field reason)" >&2
  exit 1
fi
echo "converged: accepting"
"${navctl[@]}" calibration accept
echo
echo "true mounting (truth.json):"
tr -d ' \n' <"$run/truth.json"
echo
echo "old (before) and new (accepted) are in the accept reply above; stored now, with sigma:"
sed -n '/^\[current\]/,/^$/p' "$run/state/calibration.toml" | grep -E 'misalignment|scale_factor|accepted_utc'
echo
# Each parameter's error against the truth, in navd's own sigma (|z| <= 2 typical, > 4 suspect).
current=$(sed -n '/^\[current\]/,/^$/p' "$run/state/calibration.toml")
triple() { grep -E "^$1 *=" <<<"$2" | head -n1 | sed 's/.*\[\(.*\)\].*/\1/' | tr -d ' '; }
scalar() { grep -E "^$1 *=" <<<"$2" | head -n1 | sed 's/^[^=]*= *//'; }
truth=$(tr -d ' \n' <"$run/truth.json")
true_mis=$(grep -o '"misalignment_deg":\[[^]]*\]' <<<"$truth" | sed 's/.*\[\(.*\)\]/\1/')
true_k=$(grep -o '"scale_factor":[-0-9.eE+]*' <<<"$truth" | cut -d: -f2)
awk -v tm="$true_mis" -v tk="$true_k" -v em="$(triple misalignment_deg "$current")" \
    -v sm="$(triple sigma_misalignment_deg "$current")" -v ek="$(scalar scale_factor "$current")" \
    -v sk="$(scalar sigma_scale_factor "$current")" 'BEGIN {
  split(tm, t, ","); split(em, e, ","); split(sm, s, ","); split("alpha beta gamma", n, " ")
  print "error of the accepted calibration against the truth, in navd'"'"'s sigma:"
  for (i = 1; i <= 3; ++i)
    printf "  %-5s true %+8.4f deg  new %+8.4f +- %.4f deg  error %+.4f deg = %+.2f sigma\n",
           n[i], t[i], e[i], s[i], e[i] - t[i], (e[i] - t[i]) / s[i]
  printf "  k     true %+8.5f      new %+8.5f +- %.5f      error %+.5f     = %+.2f sigma\n",
         tk, ek, sk, ek - tk, (ek - tk) / sk }'
drift=$(status | number predicted_drift_percent_dt)
[[ -n "$drift" ]] && printf 'dead-reckoning drift this calibration implies: %.3f %% of distance travelled (1 sigma)\n' "$drift"
echo
echo "stored calibration: $run/state/calibration.toml"
echo "NMEA output:        TCP 127.0.0.1:$(grep -A8 '^\[\[output\]\]' "$run/navd.toml" | sed -n 's/^port *= *\([0-9]*\).*/\1/p' | head -n1)"
echo "logs:               $run/navd.log, $run/emulate.log"

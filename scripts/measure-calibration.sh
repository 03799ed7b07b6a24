#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Does the whole system calibrate as well as the core? For N scenarios (seeds and mountings
# varied) on the emulated realistic vehicle (navsim emulate's default: config/sim/realistic.toml)
# navd aligns moored, calibrates on TRAJ03 and the calibration is accepted at its first
# convergence; the same scenario also runs through the core alone (navsim run --json,
# first_convergence). Prints one line per run and, per parameter, rms and max of
# z = error / sigma for navd at acceptance and for the core at its first convergence.
#   scripts/measure-calibration.sh [RUNS] [SPEED]     (defaults 10 runs at speed 10)
# Needs python3 for the summary. Not a test: a measurement (minutes per run).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${NAVD_BUILD_DIR:-$root/build}"
runs="${1:-10}"
speed="${2:-10}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
results="$out/results.jsonl"

one_run() {  # seed alpha,beta,gamma k
  local seed="$1" mis="$2" k="$3" run="$out/run-$1"
  mkdir -p "$run"
  local args=(--trajectory traj03 --seed "$seed" --misalignment-deg "$mis" --scale-factor "$k")
  "$build/sim/navsim" run "${args[@]}" --scenario "$root/config/sim/realistic.toml" --json >"$run/core.json"
  "$build/sim/navsim" emulate "${args[@]}" --speed "$speed" --run-dir "$run/emu" --nmea-port 0 --dvl-port 0 \
    --pps-port 0 >"$run/emulate.out" 2>"$run/emulate.log" &
  local emu=$!
  for _ in $(seq 1 300); do [[ -s "$run/emu/navd.toml" ]] && break; sleep 0.1; done
  "$build/daemon/app/navd" --config "$run/emu/navd.toml" 2>"$run/navd.log" &
  local navd=$!
  local navctl=("$build/daemon/navctl/navctl" --socket "$run/emu/navd.sock")
  for _ in $(seq 1 100); do [[ -S "$run/emu/navd.sock" ]] && break; sleep 0.1; done
  until "${navctl[@]}" status --json 2>/dev/null | grep -q '"mode":"navigating"'; do sleep 0.5; done
  "${navctl[@]}" calibration start >/dev/null
  local accepted=""
  while kill -0 "$emu" 2>/dev/null; do
    if "${navctl[@]}" status --json 2>/dev/null | grep -q '"state":"converged"'; then
      if "${navctl[@]}" calibration accept >"$run/accept.txt" 2>&1; then accepted=1; break; fi
    fi
    sleep 0.5
  done
  kill -TERM "$navd" "$emu" 2>/dev/null || true
  wait "$navd" "$emu" 2>/dev/null || true
  if [[ -z "$accepted" ]]; then echo "{\"seed\": $seed, \"accepted\": false}" >>"$results"; return; fi
  python3 - "$run" "$seed" >>"$results" <<'EOF'
import json, re, sys
run, seed = sys.argv[1], int(sys.argv[2])
truth = json.load(open(run + "/emu/truth.json"))
core = json.load(open(run + "/core.json"))
text = open(run + "/emu/state/calibration.toml").read()
cur = text[text.index("[current]"):]
def arr(key):
    m = re.search(r"^" + key + r"\s*=\s*\[([^\]]*)\]", cur, re.M)
    return [float(x) for x in m.group(1).split(",")]
def num(key):
    return float(re.search(r"^" + key + r"\s*=\s*([-0-9.eE+]+)", cur, re.M).group(1))
navd = {"est": arr("misalignment_deg") + [num("scale_factor")],
        "sigma": arr("sigma_misalignment_deg") + [num("sigma_scale_factor")]}
fc = core.get("first_convergence")
corep = {"est": fc["misalignment_est_deg"] + [fc["scale_factor_est"]],
         "sigma": fc["misalignment_sigma_deg"] + [fc["scale_factor_sigma"]]} if fc else None
true = truth["misalignment_deg"] + [truth["scale_factor"]]
print(json.dumps({"seed": seed, "accepted": True, "true": true, "navd": navd, "core": corep}))
EOF
}

mountings=("1.2,-2.0,3.1 0.045" "-0.8,1.1,-2.4 0.032" "0.69,-2.19,1.36 0.054" "2.5,0.4,-1.0 -0.02"
           "-1.6,1.5,2.3 0.01" "0.3,-0.7,4.0 0.07" "-2.2,-1.3,0.8 -0.04" "1.0,2.0,-3.0 0.025"
           "0.0,0.0,0.0 0.0" "-0.5,0.9,1.7 0.06")
for i in $(seq 1 "$runs"); do
  read -r mis k <<<"${mountings[$(((i - 1) % ${#mountings[@]}))]}"
  seed=$((30 + i))
  one_run "$seed" "$mis" "$k"
  tail -n1 "$results"
done

python3 - "$results" <<'EOF'
import json, math, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
ok = [r for r in rows if r.get("accepted")]
print(f"\n{len(ok)} of {len(rows)} runs accepted through navd")
names = ["alpha", "beta", "gamma", "k"]
for who in ("navd", "core"):
    print(f"{who}: " + "; ".join(
        f"{n} rms z {math.sqrt(sum(z*z for z in zs)/len(zs)):.2f} max |z| {max(abs(z) for z in zs):.2f}"
        for i, n in enumerate(names)
        for zs in [[(r[who]['est'][i] - r['true'][i]) / r[who]['sigma'][i] for r in ok if r.get(who)]] if zs))
    for i, n in enumerate(names):
        errs = [r[who]['est'][i] - r['true'][i] for r in ok if r.get(who)]
        if errs:
            print(f"  {n}: error mean {sum(errs)/len(errs):+.5f} rms {math.sqrt(sum(e*e for e in errs)/len(errs)):.5f}")
EOF

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Configures and builds navd (Release, -O2) into build/.
#   scripts/build.sh             everything: the programs, manual pages, tests and benchmarks
#   scripts/build.sh TARGET...   only those targets (scripts/run.sh: the programs it runs); a new
#                                build tree is then configured without the tests and benchmarks,
#                                whose packages need not be installed for it
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${NAVD_BUILD_DIR:-$root/build}"
if (($#)); then
  "$root/scripts/setup-deps.sh" --run
  options=()
  [[ -f "$build/CMakeCache.txt" ]] || options=(-DNAVD_BUILD_TESTS=OFF -DNAVD_BUILD_BENCH=OFF)
  targets=(--target "$@")
else
  "$root/scripts/setup-deps.sh"
  options=(-DNAVD_BUILD_TESTS=ON -DNAVD_BUILD_BENCH=ON)
  targets=()
fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${options[@]}" >/dev/null
cmake --build "$build" -j "$(nproc)" "${targets[@]}"

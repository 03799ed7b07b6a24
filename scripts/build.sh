#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Configures and builds navd (Release, -O2) into build/: everything (the tests and benchmarks
# too), or only the targets named.
#   scripts/build.sh [TARGET...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup-deps.sh"
build="${NAVD_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
targets=()
(($#)) && targets=(--target "$@")
cmake --build "$build" -j "$(nproc)" "${targets[@]}"

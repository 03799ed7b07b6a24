#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs every test with CTest, then
# runs every libFuzzer target for a short, bounded time (FUZZ_SECONDS each, default 10).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
build="${NAVD_BUILD_DIR:-$root/build}"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout 1200
FUZZ_SECONDS="${FUZZ_SECONDS:-10}" "$root/scripts/fuzz-smoke.sh"

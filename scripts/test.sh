#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The README's test command: installs what is missing, builds, runs every test with CTest, then
# runs every libFuzzer target for a short, bounded time (FUZZ_SECONDS each, default 10).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
build="${NAVD_BUILD_DIR:-$root/build}"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout 1200 | tee "$log"
FUZZ_SECONDS="${FUZZ_SECONDS:-10}" "$root/scripts/fuzz-smoke.sh" | tee -a "$log"
# One closing line for both: CTest's count plus one per fuzz target that ran clean.
ctest_total=$(sed -n 's/.*tests passed, \([0-9]*\) tests failed out of \([0-9]*\).*/\2/p' "$log" | tail -n1)
fuzz_ok=$(grep -c '^fuzz-smoke: .* ok, ' "$log" || true)
echo "tests: $((ctest_total + fuzz_ok)) passed, 0 failed"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds the Debian packages the Debian way (dpkg-buildpackage -us -uc -b) from a copy of the
# source tree, so the build writes nothing into the checkout: the copy is OUT/navd-src and
# dpkg-buildpackage puts the .debs, .buildinfo and .changes beside it, in OUT.
#   build_debs.sh SOURCE_DIR OUT_DIR
# DEB_BUILD_OPTIONS: default "nocheck parallel=<nproc>" (the project's own suite has run the
# tests; the package build need not run them again).
set -euo pipefail
src="$(cd "$1" && pwd -P)"
out="$2"
mkdir -p "$out"
out="$(cd "$out" && pwd -P)"
tree="$out/navd-src"

# A stale package from an earlier run must not pass for this one.
rm -rf "$tree"
rm -f "$out"/*.deb "$out"/*.changes "$out"/*.buildinfo "$out"/build.log
mkdir -p "$tree"

# The files of the checkout (tracked and new, not the ignored build trees); without git, the
# tree without build*/ and out/.
if git -C "$src" rev-parse --show-toplevel >/dev/null 2>&1 &&
   [[ "$(git -C "$src" rev-parse --show-toplevel)" == "$src" ]]; then
  (cd "$src" && git ls-files -z --cached --others --exclude-standard |
     while IFS= read -r -d '' f; do [[ -e "$f" ]] && printf '%s\0' "$f"; done |
     tar --null -T - -cf -) | tar -C "$tree" -xf -
else
  tar -C "$src" --exclude='./build*' --exclude=./out --exclude=./.git -cf - . | tar -C "$tree" -xf -
fi

export DEB_BUILD_OPTIONS="${DEB_BUILD_OPTIONS:-nocheck parallel=$(nproc)}"
start=$(date +%s)
if ! (cd "$tree" && dpkg-buildpackage -us -uc -b) >"$out/build.log" 2>&1; then
  echo "dpkg-buildpackage failed (DEB_BUILD_OPTIONS=$DEB_BUILD_OPTIONS); the end of $out/build.log:" >&2
  tail -n 60 "$out/build.log" >&2
  exit 1
fi
echo "dpkg-buildpackage -us -uc -b (DEB_BUILD_OPTIONS=$DEB_BUILD_OPTIONS): $(( $(date +%s) - start )) s"
rm -rf "$tree"
ls -1 "$out"/*.deb

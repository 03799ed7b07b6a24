#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# lintian on every built package (the .changes names them all, the -dbgsym ones too): any tag
# at error, warning or info level fails. An override belongs in debian/*.lintian-overrides
# with a comment saying why it is right; overridden tags are not printed.
#   lintian.sh PACKAGE_DIR
set -euo pipefail
dir="$1"
shopt -s nullglob
changes=("$dir"/navd_*.changes)
if ((${#changes[@]} != 1)); then
  echo "expected one navd_*.changes in $dir, found ${#changes[@]}" >&2
  exit 1
fi
echo "lintian --display-info --fail-on error,warning,info ${changes[0]}"
set +e
# As root (CI) lintian says so on stderr; that notice is not a tag.
tags=$(lintian --display-info --fail-on error,warning,info "${changes[0]}" 2>&1)
rc=$?
tags=$(grep -v '^running with root privileges is not recommended!$' <<<"$tags" || true)
printed="$tags"
# The per-binary spelling-error-in-binary overrides (debian/*.lintian-overrides says why) cover
# compiler fragments that come and go with the code: one that no longer matches (lintian says
# "mismatched-override" when another binary of the package still has the tag, "unused-override"
# when none has) is not a defect; nor is lintian's "N:" note that counts them.
tags=$(grep -Ev '^N: |^[IW]: [a-z-]+: (unused|mismatched)-override spelling-error-in-binary \* \[usr/bin/[a-z]+\] ' <<<"$tags" || true)
set -e
# lintian's exit status counts the tags filtered above as well: it fails alone only when it
# printed nothing (it could not run).
if [[ -n "$tags" ]] || { ((rc != 0)) && [[ -z "$printed" ]]; }; then
  printf '%s\n' "$tags"
  echo "lintian: $(grep -c '^[EWI]:' <<<"$tags" || true) tags (exit $rc)" >&2
  exit 1
fi
debs=("$dir"/*.deb)
echo "lintian: no tags on the ${#debs[@]} packages of $(basename "${changes[0]}")"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The version is set once, in CMake's project(); the Debian changelog's newest entry must
# name the same one (a native package: no Debian revision).
#   version.sh SOURCE_DIR PROJECT_VERSION
set -euo pipefail
changelog_version=$(dpkg-parsechangelog -l "$1/debian/changelog" -S Version)
if [[ "$changelog_version" != "$2" ]]; then
  echo "debian/changelog's newest version is $changelog_version, CMake's project version is $2:" \
       "add a changelog entry (dch -v $2) or fix project()" >&2
  exit 1
fi
echo "debian/changelog and CMake agree: $2"

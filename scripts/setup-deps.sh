#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the Debian 12 packages navd needs, by name, only where missing (idempotent).
set -euo pipefail
pkgs=(
  build-essential cmake ninja-build pkg-config clang
  libeigen3-dev libgeographiclib-dev libboost-dev libgpiod-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev libsystemd-dev
  libncurses-dev libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox socat tmux gpsd gpsd-clients
  help2man man-db systemd
  debhelper lintian
)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
fi

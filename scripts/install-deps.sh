#!/usr/bin/env bash
# Installs the Debian 12 packages touchgrasp builds and runs with, and only
# those that are missing. Safe to run again: a machine that has everything
# gets no apt-get call at all.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libpcl-dev libcgal-dev libcgal-demo libompl-dev libode-dev
  nlohmann-json3-dev libcli11-dev liburdfdom-dev liburdfdom-headers-dev
  libgtest-dev libbenchmark-dev gnuplot-nox libtinyobjloader-dev libqhull-dev
  clang libclang-rt-14-dev
  # view-run inlines three.js; its browser tests run chromium and read its PNG screenshots
  libjs-three chromium libpng-dev
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

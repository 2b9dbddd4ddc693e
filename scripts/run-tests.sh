#!/usr/bin/env bash
# The README's test command: installs what is missing, builds (Release, -j2)
# and runs every test with ctest. BUILD_DIR overrides the build folder.
# The build is a unity build (CMake joins each target's sources in batches
# of eight): 11 min instead of 15 on a fresh clone of this 2-core machine,
# since the headers every file includes (Eigen, nlohmann/json, CLI11) are
# compiled once a batch. UNITY_BUILD=OFF builds every file on its own.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}

./scripts/install-deps.sh
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD="${UNITY_BUILD:-ON}"
cmake --build "$build_dir" -j2
ctest --test-dir "$build_dir" -j2 --output-on-failure --timeout 600

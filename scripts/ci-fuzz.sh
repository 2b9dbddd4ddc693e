#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, ASan + UBSan) in their own build
# folder and runs each for a bounded time, seeded with the repository's test
# and data files. Prints the executions per target; fails when a target
# crashes, leaks, times out or runs out of memory, and keeps the input that
# did it under $BUILD_DIR/fuzz-artifacts/<target>/ (move it to
# tests/regressions/<reader>/ and add a line to tests/regressions/manifest.txt).
#   FUZZ_SECONDS  seconds per target (default 60)
#   FUZZ_JOBS     targets fuzzed at the same time, one core each (default 2)
#   FUZZ_TARGETS  space-separated subset (default: all)
#   BUILD_DIR     build folder (default build-fuzz)
#   FUZZ_NO_BUILD=1  run the targets already built there
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir=$(pwd)
build_dir=${BUILD_DIR:-build-fuzz}
seconds=${FUZZ_SECONDS:-60}
jobs=${FUZZ_JOBS:-2}
targets=${FUZZ_TARGETS:-"cloud_ply mesh obj scene faces grasps hand_profile urdf"}

# -DTOUCHGRASP_FUZZ=ON: the sanitizers everywhere, coverage instrumentation
# (fuzzer-no-link) in the reader modules (CMakeLists.txt); the fuzz targets
# themselves link the libFuzzer driver.
if [[ -z ${FUZZ_NO_BUILD:-} ]]; then
  # -O1 -g1 as in ci-sanitize.sh: line numbers in reports, half the compile time.
  CC=clang CXX=clang++ cmake -S . -B "${build_dir}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
    -DTOUCHGRASP_FUZZ=ON -DTOUCHGRASP_BUILD_TESTS=OFF -DTOUCHGRASP_BUILD_BENCHMARKS=OFF
  build_targets=()
  for target in ${targets}; do build_targets+=("fuzz_${target}"); done
  cmake --build "${build_dir}" -j2 --target "${build_targets[@]}"
fi

# Seed files per target: the test inputs and bundled data that reader reads.
seeds_of() {
  case $1 in
    cloud_ply) ls tests/extract-faces/data/*.ply tests/malformed/files/cloud_*.ply \
                  tests/compare-outputs/cases/cloud*.ply tests/inspect/cases/*.ply data/recorded/*/contacts.ply ;;
    mesh) ls data/objects/*.off data/objects/*.stl tests/malformed/files/mesh_* \
             tests/compare-outputs/cases/tetra*.ply tests/triangulate/golden/*.surface.ply \
             fuzz/seeds/*.obj ;;
    obj) ls tests/malformed/files/mesh_obj_* fuzz/seeds/*.obj ;;
    scene) ls data/scenes/*.json data/recorded/*/scene.json tests/malformed/files/scene_*.json ;;
    faces) ls tests/extract-faces/golden/*.faces.json ;;
    grasps) ls tests/filter-grasps/golden/*.grasps.json ;;
    hand_profile) ls data/hands/*.json tests/filter-grasps/data/narrow-hand.json tests/malformed/files/hand_*.json ;;
    urdf) ls data/robots/*.urdf ;;
  esac 2>/dev/null || true
}

# The mesh target reads its first byte as the source name's extension
# (0 .off, 1 .ply, 2 .stl, 3 none, 4 .obj), so its seeds get that byte prepended.
mesh_prefix() {
  case $1 in
    *.off) printf '\000' ;;
    *.ply) printf '\001' ;;
    *.stl) printf '\002' ;;
    *.obj) printf '\004' ;;
    *) printf '\003' ;;
  esac
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=${source_dir}/fuzz/lsan.supp}
export TOUCHGRASP_DATA_DIR=${source_dir}/data
# One target: seeds, a bounded run, and one summary line in its .result
# file (status 0 ok, else the failure), so targets can run side by side.
fuzz_one() {
  local target=$1
  local seeds=${build_dir}/fuzz-seeds/${target}
  local corpus=${build_dir}/fuzz-corpus/${target}
  local artifacts=${build_dir}/fuzz-artifacts/${target}
  local log=${build_dir}/fuzz-${target}.log
  local result=${build_dir}/fuzz-${target}.result
  rm -rf "${seeds}" "${result}" && mkdir -p "${seeds}" "${corpus}" "${artifacts}"
  local count=0 file name
  for file in $(seeds_of "${target}"); do
    [[ $(stat -c %s "${file}") -le 65536 ]] || continue
    name=${seeds}/$(echo "${file}" | tr / _)
    if [[ ${target} == mesh ]]; then
      { mesh_prefix "${file}"; cat "${file}"; } > "${name}"
    else
      cp "${file}" "${name}"
    fi
    count=$((count + 1))
  done
  echo "== fuzz_${target}: ${seconds} s, ${count} seed files"
  local status=0
  "${build_dir}/fuzz/fuzz_${target}" -max_len=65536 -rss_limit_mb=2048 -timeout=10 \
    -max_total_time="${seconds}" -print_final_stats=1 -artifact_prefix="${artifacts}/" \
    "${corpus}" "${seeds}" > "${log}" 2>&1 || status=$?
  local runs
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "${log}" | tail -1)
  if [[ ${status} != 0 ]]; then
    echo "fuzz_${target}: FAILED (status ${status}) after ${runs:-?} executions; input: $(ls "${artifacts}" | tr '\n' ' ')" > "${result}"
    grep -m 20 -E "ERROR|SUMMARY|runtime error|terminate|internal error|#[0-9]+ 0x" "${log}" || true
  else
    echo "fuzz_${target}: ok, ${runs:-?} executions in ${seconds} s, corpus $(ls "${corpus}" | wc -l) inputs" > "${result}"
  fi
}

running=0
for target in ${targets}; do
  fuzz_one "${target}" &
  running=$((running + 1))
  if [[ ${running} -ge ${jobs} ]]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait
failed=()
summary=()
for target in ${targets}; do
  line=$(cat "${build_dir}/fuzz-${target}.result" 2>/dev/null || echo "fuzz_${target}: FAILED (no result)")
  summary+=("${line}")
  [[ ${line} == *": ok,"* ]] || failed+=("${target}")
done
echo "== fuzz summary"
printf '%s\n' "${summary[@]}"
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "ci-fuzz: crashes in: ${failed[*]} (inputs under ${build_dir}/fuzz-artifacts/, logs ${build_dir}/fuzz-<target>.log)"
  exit 1
fi

#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (-DTOUCHGRASP_SANITIZE=ON) in its own build folder. Any sanitizer report
# fails the test it happens in: ASan aborts on the first error, UBSan is
# built with -fno-sanitize-recover, and leaks are reported at exit.
# The build is clang's with the libFuzzer instrumentation as well
# (-DTOUCHGRASP_FUZZ=ON), so the same folder holds the fuzz targets and
# scripts/ci-fuzz.sh can run them without building the libraries a second
# time (FUZZ_NO_BUILD=1 BUILD_DIR=<this folder>): CI compiles the
# instrumented code once. The coverage instrumentation (only in the reader
# modules, CMakeLists.txt) only counts; without the libFuzzer driver its
# callbacks are the sanitizer runtime's no-ops.
#   BUILD_DIR        build folder (default build-asan)
#   SANITIZE_EXCLUDE ctest -LE regex of labels left out (default "slow": the
#                    end-to-end pipelines, minutes each already without ASan;
#                    their stages are covered by the per-tool tests)
#   SANITIZE_TARGETS build only these targets (default: all)
#   SANITIZE_TESTS   ctest -R regex, run only these tests (default: all)
#   UNITY_BUILD      ON (default) or OFF, as in scripts/run-tests.sh
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build-asan}
exclude=${SANITIZE_EXCLUDE-slow}

# -O1 -g1: what the sanitizers' documentation recommends for usable reports
# (line numbers in every frame), and half the compile time of -O2 -g on the
# CGAL translation units (51 s against 109 s for triangulation_cgal.cpp).
CC=clang CXX=clang++ cmake -S . -B "${build_dir}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTOUCHGRASP_SANITIZE=ON \
  -DTOUCHGRASP_FUZZ=ON -DTOUCHGRASP_BUILD_BENCHMARKS=OFF -DCMAKE_UNITY_BUILD="${UNITY_BUILD:-ON}" \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
if [[ -n ${SANITIZE_TARGETS:-} ]]; then
  # shellcheck disable=SC2086
  cmake --build "${build_dir}" -j2 --target ${SANITIZE_TARGETS}
else
  cmake --build "${build_dir}" -j2
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$(pwd)/fuzz/lsan.supp}
ctest_args=(--test-dir "${build_dir}" -j2 --output-on-failure --timeout 1800)
[[ -n ${exclude} ]] && ctest_args+=(-LE "${exclude}")
[[ -n ${SANITIZE_TESTS:-} ]] && ctest_args+=(-R "${SANITIZE_TESTS}")
ctest "${ctest_args[@]}"

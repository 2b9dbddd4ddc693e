#!/usr/bin/env bash
# One fault case of tests/faults (registered by CMakeLists.txt as faults.<case>).
# Usage: fault_case.sh CASE WORK_DIR DATA_DIR SAMPLE_SURFACE [SIMULATE_EXPLORE]
#        fault_case.sh sig{int,term}-execute WORK_DIR DATA_DIR SAMPLE_SURFACE EXTRACT_FACES FILTER_GRASPS EXECUTE_GRASP
# Every case checks the rule of the team brief: a clear one-line error naming
# the file, a non-zero status, and no partial or clobbered output.
set -uo pipefail
case_name=$1 work=$2 data=$3 sample_surface=$4 simulate_explore=${5:-}
extract_faces=${5:-} filter_grasps=${6:-} execute_grasp=${7:-}

fail() { echo "FAIL (${case_name}): $*" >&2; exit 1; }

rm -rf "${work}" && mkdir -p "${work}" && cd "${work}" || fail "cannot make ${work}"
mesh=${data}/objects/box.off

# Sends SIG$1 to pid $2 after ${FAULT_SIGNAL_DELAY:-3} s, waits at most 30 s
# for it to end, and leaves its exit status in `status`.
interrupt_and_wait() {
  local signal=$1 pid=$2 sent ended
  # In the middle of the run: well after start-up, long before its end.
  sleep "${FAULT_SIGNAL_DELAY:-3}"
  kill -0 "${pid}" 2>/dev/null || fail "the tool ended before the signal; stderr: $(cat stderr.txt)"
  sent=$(date +%s.%N)
  kill -s "${signal}" "${pid}"
  # Bounded wait: a tool that ignores the signal fails the case.
  for _ in $(seq 1 300); do
    kill -0 "${pid}" 2>/dev/null || break
    sleep 0.1
  done
  if kill -0 "${pid}" 2>/dev/null; then
    kill -KILL "${pid}"
    fail "still running 30 s after SIG${signal}"
  fi
  wait "${pid}"
  status=$?
  ended=$(date +%s.%N)
  echo "SIG${signal}: status ${status}, ended $(awk -v a="${sent}" -v b="${ended}" 'BEGIN { printf "%.2f", b - a }') s after the signal, stderr: '$(cat stderr.txt)'"
  [[ ${status} != 0 ]] || fail "exit status 0 after SIG${signal}"
  grep -q "interrupted" stderr.txt || fail "no message on stderr after SIG${signal}: '$(cat stderr.txt)'"
}

# The folder must hold nothing but `expected` (names, sorted): no temporary
# file of an atomic write may survive a failed or interrupted run.
expect_listing() {
  local folder=$1 expected=$2 actual
  actual=$(ls -A "${folder}" | sort | tr '\n' ' ')
  [[ "${actual}" == "${expected}" ]] || fail "${folder} holds '${actual}', expected '${expected}'"
}

case "${case_name}" in
  unwritable-folder)
    # We run as root in CI, where permission bits do not stop writes: the tool
    # runs as nobody (setpriv), the folder belongs to root with mode 755.
    mkdir out && chmod 755 out
    runner=()
    if [[ $(id -u) == 0 ]]; then
      runner=(setpriv --reuid=65534 --regid=65534 --clear-groups)
    else
      chmod 555 out
    fi
    "${runner[@]}" "${sample_surface}" "${mesh}" -o out/cloud.ply -n 100 2>stderr.txt
    status=$?
    [[ ${status} == 1 ]] || fail "exit status ${status}, expected 1 (work failed); stderr: $(cat stderr.txt)"
    grep -q "out/cloud\.ply" stderr.txt || fail "stderr does not name the output: $(cat stderr.txt)"
    [[ $(wc -l < stderr.txt) == 1 ]] || fail "stderr is not one line: $(cat stderr.txt)"
    expect_listing out ""
    ;;

  full-disk)
    # /dev/full: every write fails with ENOSPC.
    "${sample_surface}" "${mesh}" -o /dev/full -n 2000 2>stderr.txt
    status=$?
    [[ ${status} == 1 ]] || fail "exit status ${status}, expected 1; stderr: $(cat stderr.txt)"
    grep -q "/dev/full" stderr.txt || fail "stderr does not name /dev/full: $(cat stderr.txt)"
    [[ $(wc -l < stderr.txt) == 1 ]] || fail "stderr is not one line: $(cat stderr.txt)"
    expect_listing . "stderr.txt "
    ;;

  sigint-explore | sigterm-explore)
    signal=INT
    [[ "${case_name}" == sigterm-explore ]] && signal=TERM
    [[ -x "${simulate_explore}" ]] || fail "no simulate-explore given"
    mkdir out
    printf 'previous run, must survive\n' > out/contacts.ply
    printf 'previous log, must survive\n' > out/log.json
    cp out/contacts.ply before.ply && cp out/log.json before.json
    # Job control, so the background tool does not inherit an ignored SIGINT.
    set -m
    "${simulate_explore}" "${data}/scenes/sphere.json" -o out/contacts.ply --log out/log.json \
      --steps 100000 2>stderr.txt &
    pid=$!
    set +m
    interrupt_and_wait "${signal}" "${pid}"
    cmp -s out/contacts.ply before.ply || fail "pre-existing out/contacts.ply was clobbered"
    cmp -s out/log.json before.json || fail "pre-existing out/log.json was clobbered"
    expect_listing out "contacts.ply log.json "
    ;;

  sigint-execute | sigterm-execute)
    # A grasp of the box from a sampled cloud, held for 10 minutes of
    # simulated time after the lift: the signal lands in the simulation.
    signal=INT
    [[ "${case_name}" == sigterm-execute ]] && signal=TERM
    [[ -x "${execute_grasp}" ]] || fail "no execute-grasp given"
    scene=${data}/scenes/box.json
    "${sample_surface}" "${mesh}" -o cloud.ply -n 1500 --seed 17 --scene "${scene}" || fail "sample-surface"
    "${extract_faces}" cloud.ply -o faces.json || fail "extract-faces"
    "${filter_grasps}" faces.json -o grasps.json || fail "filter-grasps"
    mkdir out
    printf 'previous result, must survive\n' > out/result.json
    cp out/result.json before.json
    set -m
    "${execute_grasp}" "${scene}" cloud.ply grasps.json -o out/result.json --hold-time 600 2>stderr.txt &
    pid=$!
    set +m
    interrupt_and_wait "${signal}" "${pid}"
    cmp -s out/result.json before.json || fail "pre-existing out/result.json was clobbered"
    expect_listing out "result.json "
    ;;

  concurrent-writers)
    # Each run alone first: the references (same seed, same bytes).
    mkdir ref out
    "${sample_surface}" "${mesh}" -o ref/a.ply -n 300000 --seed 1 || fail "reference a"
    "${sample_surface}" "${mesh}" -o ref/b.ply -n 300000 --seed 2 || fail "reference b"
    # Two tools into one folder at once, different names ...
    "${sample_surface}" "${mesh}" -o out/a.ply -n 300000 --seed 1 & pid_a=$!
    "${sample_surface}" "${mesh}" -o out/b.ply -n 300000 --seed 2 & pid_b=$!
    wait ${pid_a} || fail "run a failed"
    wait ${pid_b} || fail "run b failed"
    cmp -s out/a.ply ref/a.ply || fail "out/a.ply differs from the run alone"
    cmp -s out/b.ply ref/b.ply || fail "out/b.ply differs from the run alone"
    # ... and the same name: the survivor is one whole output, not a mix.
    "${sample_surface}" "${mesh}" -o out/same.ply -n 300000 --seed 1 & pid_a=$!
    "${sample_surface}" "${mesh}" -o out/same.ply -n 300000 --seed 2 & pid_b=$!
    wait ${pid_a} || fail "run same/1 failed"
    wait ${pid_b} || fail "run same/2 failed"
    cmp -s out/same.ply ref/a.ply || cmp -s out/same.ply ref/b.ply || fail "out/same.ply is neither whole output"
    expect_listing out "a.ply b.ply same.ply "
    ;;

  *) fail "unknown case" ;;
esac
echo "ok (${case_name})"

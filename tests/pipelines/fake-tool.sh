#!/usr/bin/env bash
# Stand-in for every touchgrasp tool in the pipeline tests: writes each file
# named by -o, --log, --output-at-steps, --markdown or --summary (one line: the tool's name)
# and nothing else. When an output path contains $TG_FAKE_FAIL, it fails
# like a real tool (one error line, exit 1, no output).
set -euo pipefail
tool=$(basename "$0")
outputs=()
while [ $# -gt 0 ]; do
  case "$1" in
    -o|--log|--output-at-steps|--markdown|--summary) outputs+=("$2"); shift 2 ;;
    *) shift ;;
  esac
done
for output in "${outputs[@]}"; do
  if [ -n "${TG_FAKE_FAIL:-}" ] && [[ "$output" == *"$TG_FAKE_FAIL"* ]]; then
    echo "$tool: error: simulation diverged (fake)" >&2
    exit 1
  fi
done
for output in "${outputs[@]}"; do
  if [ "$output" = "-" ]; then echo "$tool"; else echo "$tool" > "$output"; fi
done

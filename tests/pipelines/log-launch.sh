#!/usr/bin/env bash
# A LAUNCH prefix for the pipeline tests: appends "<tool> <first output>" to
# $TG_LAUNCH_LOG, then runs the command (as srun would).
set -euo pipefail
tool=$(basename "$1")
output=
previous=
for arg in "$@"; do
  if [ "$previous" = "-o" ]; then output=$arg; fi
  previous=$arg
done
echo "$tool $output" >> "$TG_LAUNCH_LOG"
exec "$@"

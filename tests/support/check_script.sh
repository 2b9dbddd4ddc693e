# Sourced by the shell tests after they have resolved their arguments: the
# rest of the script runs in a fresh folder, removed on exit, and counts its
# failed checks.
#   fail WHAT    report a failed check
#   ok WHAT      report a passed one
#   finish TEXT  print TEXT when no check failed; exit status 1 when one did
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { echo "ok: $*"; }
finish() {
  [ "$failures" = 0 ] && echo "$1"
  exit $((failures > 0))
}

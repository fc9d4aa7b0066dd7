# What an end-to-end script of Tests/cli needs first, sourced: $arco, a scratch directory it runs in
# (removed on exit), and pass/fail counters that `finish NAME` reports and turns into the exit status.
set -u
arco=${ARCO:?set ARCO to the arco binary}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
passed=0
failed=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }
finish() {
  echo "$1: $passed passed, $failed failed"
  [[ $failed -eq 0 ]]
}

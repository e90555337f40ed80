#!/usr/bin/env bash
# star-rt game: bad input gives one clear line and a non-zero exit; with no
# display at all it says so (it never crashes or hangs).
# Usage: game_bad_input.sh <star-rt> <source-dir>
set -uo pipefail
STAR=$1
fail() { echo "FAIL: $*"; exit 1; }
expect_fail() {  # expect_fail <pattern> args...
  local pat=$1; shift
  out=$(timeout 20 env -u DISPLAY "$STAR" "$@" 2>&1 >/dev/null); rc=$?
  [ $rc -ne 0 ] || fail "'$*' succeeded"
  [ $rc -ne 124 ] || fail "'$*' hung"
  [ "$(echo "$out" | wc -l)" = 1 ] || fail "'$*' printed more than one line: $out"
  echo "$out" | grep -q -- "$pat" || fail "'$*' said: $out"
}
expect_fail "unknown game 'nosuch'" game nosuch
expect_fail "SDL video" game rooftop
expect_fail "scale" game rooftop --scale 9
expect_fail "seed" game rooftop --seed abc
echo PASS

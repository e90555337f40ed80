#!/usr/bin/env bash
# star-rt play / bench game: bad input gives one clear line and a non-zero exit.
set -u
BIN="$1"
fail=0
expect_error() {  # expect_error <pattern> <args...>
  local pattern="$1"; shift
  local err rc
  err=$("$BIN" "$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -eq 0 ]; then echo "FAIL: '$*' exited 0"; fail=1; return; fi
  if [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ]; then echo "FAIL: '$*' printed more than one line: $err"; fail=1; fi
  if ! printf '%s' "$err" | grep -q -- "$pattern"; then echo "FAIL: '$*': '$err' lacks '$pattern'"; fail=1; fi
}
expect_error "unknown game 'nope'" play --game nope --seed 1
expect_error "unknown game 'nope'" bench game --game nope --frames 10
expect_error "--bogus" play --game rooftop --bogus
expect_error "--player" play --game rooftop --player nobody
expect_error "cannot write '/nonexistent-dir/x.json'" play --game rooftop --seed 1 --max-seconds 1 --out /nonexistent-dir/x.json
expect_error "cannot write '/nonexistent-dir/x.json'" bench game --game rooftop --frames 10 --out /nonexistent-dir/x.json
expect_error "frames" bench game --game rooftop --frames -5
exit $fail

#!/usr/bin/env bash
# Bad input for the screen path (play --screen, eval --screen dino, collect
# screen): no display, no such window, a window closed mid-game, Chromium
# missing. Each gives one line on stderr, a non-zero exit, and leaves no
# process (Xvfb, Chromium, the game) or profile directory behind.
# Usage: screen_play_errors.sh <star-rt> <source-dir>
set -euo pipefail
STAR=$1; SRC=$2
fail() { echo "FAIL: $*"; exit 1; }
profiles() { local n=0 d; for d in /tmp/star-rt-chromium-*; do [ -e "$d" ] && n=$((n + 1)); done; echo $n; }
xvfbs() { pgrep -c -x Xvfb || true; }
one_line_error() {  # expect <grep pattern> <command...>: fails, one line, matching
  local pat=$1; shift
  local out rc=0
  out=$("$@" 2>&1) || rc=$?
  [ "$rc" != 0 ] || fail "succeeded: $*"
  [ "$(printf '%s\n' "$out" | wc -l)" = 1 ] || fail "more than one line from $*: $out"
  printf '%s\n' "$out" | grep -qi -- "$pat" || fail "'$pat' not in: $out"
  echo "ok: $out"
}
if [ "${INSIDE_XVFB:-}" != 1 ]; then
  profiles_before=$(profiles); xvfb_before=$(xvfbs)
  # No display at all.
  one_line_error "DISPLAY" env -u DISPLAY "$STAR" play --screen --window "star-rt rooftop" --max-seconds 1
  one_line_error "display" env DISPLAY=:4997 "$STAR" play --screen --window "star-rt rooftop" --max-seconds 1
  # Chromium missing: refused before anything starts.
  one_line_error "not found" env -u DISPLAY "$STAR" eval --screen dino --games 1 --chromium /nonexistent/chromium
  one_line_error "not found" env -u DISPLAY "$STAR" collect screen --minutes 0.1 --chromium /nonexistent/chromium --out "$(mktemp -d)/p"
  one_line_error "expected dino" "$STAR" eval --screen pong --games 1
  one_line_error "--window" "$STAR" play --screen --max-seconds 1
  # At most as many as before: the previous X test's server may still have been
  # exiting when we counted.
  [ "$(profiles)" -le "$profiles_before" ] || fail "a Chromium profile was left behind"
  [ "$(xvfbs)" -le "$xvfb_before" ] || fail "an Xvfb was left behind"
  exec env -u DISPLAY INSIDE_XVFB=1 "$SRC/scripts/with-xvfb.sh" bash "$0" "$@"
fi
# Under a private Xvfb from here on.
one_line_error "not found" "$STAR" play --screen --window "no such window here" --max-seconds 1
# A window closed mid-game: the rooftop game in its SDL window, killed while played.
tmp=$(mktemp -d); game=""
cleanup() { if [ -n "$game" ]; then kill "$game" 2>/dev/null || true; fi; wait 2>/dev/null || true; rm -rf "$tmp"; }
trap cleanup EXIT
"$STAR" game rooftop --seed 3 --max-seconds 60 >"$tmp/game.log" 2>&1 &
game=$!
# Killed 3 s after its window is mapped (on a loaded machine the window can
# take seconds to appear; a kill before it would test "no such window").
( timeout 30 xdotool search --sync --onlyvisible --name "star-rt rooftop" >/dev/null 2>&1; sleep 3; kill "$game" 2>/dev/null ) &
killer=$!
rc=0
"$STAR" play --screen --window "star-rt rooftop" --wait-window 10 --max-seconds 30 >"$tmp/out" 2>"$tmp/err" || rc=$?
wait "$killer" 2>/dev/null || true
[ "$rc" != 0 ] || fail "play kept going after the window closed: $(cat "$tmp/out")"
[ "$(wc -l <"$tmp/err")" = 1 ] || fail "more than one line: $(cat "$tmp/err")"
grep -qiE "closed|vanished|unmapped" "$tmp/err" || fail "unclear error: $(cat "$tmp/err")"
echo "ok: $(cat "$tmp/err")"
echo PASS

#!/usr/bin/env bash
# star-rt capture against `star-rt game rooftop --start-paused` under a private
# Xvfb: the captured window equals the headless render of the same state, and
# bad input (no display, no such window, bad region) gives one line and rc != 0.
# Usage: screen_capture.sh <star-rt> <source-dir>
set -euo pipefail
STAR=$1; SRC=$2
if [ "${INSIDE_XVFB:-}" != 1 ]; then
  # No display: one clear line, non-zero.
  if out=$(env -u DISPLAY "$STAR" capture --window x --out /tmp/x.png 2>&1); then echo "FAIL: ran without a display"; exit 1; fi
  [ "$(echo "$out" | wc -l)" = 1 ] || { echo "FAIL: expected one line, got: $out"; exit 1; }
  echo "$out" | grep -q "DISPLAY is unset" || { echo "FAIL: $out"; exit 1; }
  exec env -u DISPLAY INSIDE_XVFB=1 "$SRC/scripts/with-xvfb.sh" bash "$0" "$@"
fi
tmp=$(mktemp -d); game=""
cleanup() { if [ -n "$game" ]; then kill "$game" 2>/dev/null || true; fi; wait 2>/dev/null || true; rm -rf "$tmp"; }
trap cleanup EXIT
"$STAR" render --game rooftop --seed 3 --ticks 0 --out "$tmp/ref.png" >/dev/null
"$STAR" game rooftop --seed 3 --start-paused --max-seconds 120 >"$tmp/game.log" 2>&1 &
game=$!
for _ in $(seq 100); do
  "$STAR" capture --list 2>/dev/null | grep -q "visible 'star-rt rooftop'" && break
  sleep 0.1
done
# The first paint may lag the window's appearance by a moment.
for _ in $(seq 20); do
  json=$("$STAR" capture --window "star-rt rooftop" --out "$tmp/cap.png" --compare "$tmp/ref.png" --json)
  echo "$json" | grep -q '"differing_pixels":0,' && break
  sleep 0.1
done
echo "$json"
echo "$json" | grep -q '"differing_pixels":0,' || { echo "FAIL: capture differs from the headless render"; exit 1; }
echo "$json" | grep -q '"method":"xshm"' || { echo "FAIL: XShm not used"; exit 1; }
echo "$json" | grep -q '"width":960,"window"' || { echo "FAIL: size"; exit 1; }
[ -s "$tmp/cap.png" ] || { echo "FAIL: no PNG written"; exit 1; }
# By id and by substring, a region.
id=$(echo "$json" | sed -E 's/.*"window":"(0x[0-9a-f]+)".*/\1/')
"$STAR" capture --window "id:$id" --region 10 20 100 50 --out "$tmp/region.png" --json | grep -q '"width":100' \
  || { echo "FAIL: region capture"; exit 1; }
"$STAR" capture --window "rt roof" --out "$tmp/sub.png" >/dev/null || { echo "FAIL: substring title"; exit 1; }
expect_fail() {  # expect_fail <pattern> args...: one line on stderr naming the problem, rc != 0
  local pat=$1; shift
  if out=$("$STAR" "$@" 2>&1 >/dev/null); then echo "FAIL: '$*' succeeded"; exit 1; fi
  [ "$(echo "$out" | wc -l)" = 1 ] || { echo "FAIL: '$*' printed more than one line: $out"; exit 1; }
  echo "$out" | grep -q "$pat" || { echo "FAIL: '$*' said: $out"; exit 1; }
}
expect_fail "not found" capture --window "no such window" --out "$tmp/n.png"
expect_fail "does not exist" capture --window id:0x7ffffff --out "$tmp/n.png"
expect_fail "outside window" capture --window "star-rt rooftop" --region 900 0 100 10 --out "$tmp/n.png"
expect_fail "window id" capture --window id:zz --out "$tmp/n.png"
expect_fail "" capture --window "star-rt rooftop" --out /nonexistent-dir/x.png
echo "PASS"

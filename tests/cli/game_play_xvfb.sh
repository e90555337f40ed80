#!/usr/bin/env bash
# star-rt game rooftop under a private Xvfb, driven by xdotool (a second,
# independent XTest client): it ticks at real time (about 60 ticks per second
# of wall clock), X makes the runner rise, Escape quits and prints the distance.
# Usage: game_play_xvfb.sh <star-rt> <source-dir>
set -euo pipefail
STAR=$1; SRC=$2
if [ "${INSIDE_XVFB:-}" != 1 ]; then exec env -u DISPLAY INSIDE_XVFB=1 "$SRC/scripts/with-xvfb.sh" bash "$0" "$@"; fi
tmp=$(mktemp -d); game=""
cleanup() { if [ -n "$game" ]; then kill "$game" 2>/dev/null || true; fi; wait 2>/dev/null || true; rm -rf "$tmp"; }
trap cleanup EXIT
"$STAR" game rooftop --seed 5 --log-state --max-seconds 90 >"$tmp/log" 2>&1 &
game=$!
for _ in $(seq 100); do
  wid=$(xdotool search --name '^star-rt rooftop$' 2>/dev/null | head -1) && [ -n "$wid" ] && break
  sleep 0.1
done
[ -n "${wid:-}" ] || { echo "FAIL: no window"; exit 1; }
xdotool windowfocus "$wid" 2>/dev/null || true
xdotool mousemove 480 160
sleep 1
xdotool keydown x; sleep 0.3; xdotool keyup x
sleep 1
# Escape, and again every 5 s on a loaded machine (a key can reach the window
# before it has the focus back); up to 20 s in all.
for _ in 1 2 3 4; do
  xdotool windowfocus "$wid" 2>/dev/null || true
  xdotool key Escape
  for _ in $(seq 100); do kill -0 "$game" 2>/dev/null || break; sleep 0.05; done
  kill -0 "$game" 2>/dev/null || break
done
kill -0 "$game" 2>/dev/null && { echo "FAIL: Escape did not quit"; exit 1; }
wait "$game"; game=""
python3 - "$tmp/log" <<'PY'
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1]) if l.startswith("{")]
ticks = [l for l in lines if "tick" in l]
res = [l for l in lines if "distance_m" in l][-1]
last = ticks[-1]
rate = last["tick"] / last["t_s"]
print(f"{last['tick']} ticks in {last['t_s']:.2f} s of wall clock = {rate:.1f}/s, distance {res['distance_m']} m")
# Fixed 60 Hz on the wall clock: never faster; slower only where a loaded
# machine starved the process and it dropped a backlog (kept loose for CI).
assert 24 < rate < 62, f"not real time: {rate} ticks/s"
assert [t["tick"] for t in ticks] == list(range(1, len(ticks) + 1)), "ticks skipped in the log"
j = next(i for i, t in enumerate(ticks) if t["jump"])
y0 = ticks[j]["y"]; ymin = min(t["y"] for t in ticks[j:j + 40])
assert ymin < y0 - 5, f"no rise after X: {y0} -> {ymin}"
assert res["distance_m"] > 0
PY
echo PASS

#!/usr/bin/env bash
# Our own game through the screen: `star-rt game rooftop` in its SDL2 window
# (real time, --log-state), played by `star-rt play --screen` (XShm frames,
# XTest keys) for 10 s (5 s was too short on a machine where the pass ran at
# 26 frames/s: no gap had come yet). The runner must jump (the game's own log shows the jump
# key held and the runner rising) and the per-stage table must include capture.
# (That a captured frame equals the render, and that an XTest key reaches the
# game, is tested in screen_capture.sh and game_play_xvfb.sh.)
# Usage: screen_play_rooftop_xvfb.sh <star-rt> <source-dir>
set -euo pipefail
STAR=$1; SRC=$2
if [ "${INSIDE_XVFB:-}" != 1 ]; then exec env -u DISPLAY INSIDE_XVFB=1 "$SRC/scripts/with-xvfb.sh" bash "$0" "$@"; fi
tmp=$(mktemp -d); game=""
cleanup() { if [ -n "$game" ]; then kill "$game" 2>/dev/null || true; fi; wait 2>/dev/null || true; rm -rf "$tmp"; }
trap cleanup EXIT
"$STAR" game rooftop --seed 5 --log-state --max-seconds 40 >"$tmp/log" 2>&1 &
game=$!
# The game logs {"window":"shown"} once its window is up and drawn: wait for
# that, so the player cannot find a window that SDL is still setting up (one
# run in ~20 found a window id that was gone a moment later).
for _ in $(seq 100); do [ -s "$tmp/log" ] && break; sleep 0.1; done
"$STAR" play --screen --window "star-rt rooftop" --wait-window 10 --game rooftop --program rooftop \
  --max-seconds 10 --json >"$tmp/play.json"
kill "$game" 2>/dev/null || true; wait "$game" 2>/dev/null || true; game=""
python3 - "$tmp/log" "$tmp/play.json" <<'PY'
import json, sys
ticks = [json.loads(l) for l in open(sys.argv[1]) if l.startswith('{"tick"')]
play = json.load(open(sys.argv[2]))
print(f"play: {play['frames']} frames in {play['seconds']:.1f} s ({play['frames_per_s']:.1f}/s), "
      f"capture {play['capture_ms_median']:.2f} ms, agent {play['agent_ms_median']:.1f} ms, jumps {play['jumps']}")
assert play["capture_method"] == "xshm", play["capture_method"]
assert play["width"] == 960 and play["height"] == 320, (play["width"], play["height"])
assert play["frames"] >= 20, "too few frames"
assert "capture" in play["stage_ms_median"] and "classify" in play["stage_ms_median"], play["stage_ms_median"]
assert play["jumps"] >= 1, "the agent never pressed jump"
held = [t for t in ticks if t["jump"]]
assert held, "no tick of the game saw the jump key held"
j = ticks.index(held[0])
y0 = ticks[j]["y"]; ymin = min(t["y"] for t in ticks[j:j + 40])
assert ymin < y0 - 5, f"the runner did not rise after the XTest jump: {y0} -> {ymin}"
print(f"game: {len(ticks)} ticks, {len(held)} with jump held, runner rose {y0 - ymin:.0f} px")
PY
echo PASS

#!/usr/bin/env bash
# star-rt watch under a private Xvfb: with the SDL window open, --record pipes
# the debugger view to ffmpeg and makes an MP4 that ffprobe reads back with the
# view's size and one frame per game tick the agent saw (60 fps of game time);
# headless (no DISPLAY) --snapshot works without a window, a window without a
# display is refused in one line, and so is an unknown overlay.
# Usage: watch_record_xvfb.sh <star-rt> <source-dir>
set -euo pipefail
STAR=$1; SRC=$2
if [ "${INSIDE_XVFB:-}" != 1 ]; then exec env -u DISPLAY INSIDE_XVFB=1 "$SRC/scripts/with-xvfb.sh" bash "$0" "$@"; fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# With the window (shown on the Xvfb display) and the recorder at once.
"$STAR" watch --game rooftop --seed 2 --max-seconds 4 --record "$tmp/w.mp4" --window --pace 0 --json > "$tmp/w.json"
ffprobe -v error -count_frames -select_streams v:0 \
  -show_entries stream=codec_name,pix_fmt,width,height,nb_read_frames,avg_frame_rate -of json "$tmp/w.mp4" > "$tmp/probe.json"
python3 - "$tmp/w.json" "$tmp/probe.json" <<'PY'
import json, sys
w = json.load(open(sys.argv[1]))
s = json.load(open(sys.argv[2]))["streams"][0]
vw, vh = (int(v) for v in w["view"].split("x"))
print(f"view {vw}x{vh}, {w['agent_steps']} agent steps over {w['frames']} ticks, "
      f"mp4 {s['width']}x{s['height']} {s['codec_name']} {s['pix_fmt']} {s['nb_read_frames']} frames at {s['avg_frame_rate']}, "
      f"view {w['view_ms_median']:.1f} ms median")
assert (s["width"], s["height"]) == (vw, vh) == (1320, 320), (s, w["view"])
assert s["codec_name"] == "h264" and s["pix_fmt"] == "yuv420p", s
assert s["avg_frame_rate"] == "60/1", s
n = int(s["nb_read_frames"])
assert n > 0 and n == w["record_frames"], (n, w["record_frames"])
# One video frame per game tick from the first observation to the last one.
assert w["frames"] - 20 <= n <= w["frames"], (n, w["frames"])
assert w["agent_steps"] > 10, w
PY

# Window keys (sent by xdotool, an independent XTest client): s switches the
# saliency overlay off, q quits (the game ends "stopped" long before 60 s).
"$STAR" watch --game rooftop --seed 2 --max-seconds 60 --json > "$tmp/k.json" 2> "$tmp/k.err" &
pid=$!
for _ in $(seq 150); do
  wid=$(xdotool search --name '^star-rt watch rooftop$' 2>/dev/null | head -1) && [ -n "$wid" ] && break
  sleep 0.1
done
[ -n "${wid:-}" ] || { kill "$pid"; echo "FAIL: no watch window"; cat "$tmp/k.err"; exit 1; }
# A key can reach the window before it has the focus on a loaded machine:
# resend s until watch says the overlay went off (it logs each toggle).
for _ in 1 2 3 4 5; do
  xdotool windowfocus "$wid" 2>/dev/null || true
  xdotool key s
  for _ in $(seq 40); do grep -q "saliency off" "$tmp/k.err" && break; sleep 0.05; done
  grep -q "saliency off" "$tmp/k.err" && break
done
for _ in 1 2 3 4; do  # resend on a loaded machine, as game_play_xvfb.sh does
  xdotool windowfocus "$wid" 2>/dev/null || true
  xdotool key q
  for _ in $(seq 60); do kill -0 "$pid" 2>/dev/null || break; sleep 0.05; done
  kill -0 "$pid" 2>/dev/null || break
done
kill -0 "$pid" 2>/dev/null && { kill "$pid"; echo "FAIL: q did not quit"; exit 1; }
wait "$pid"
python3 - "$tmp/k.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(f"window keys: cause {j['cause']} after {j['frames']} ticks, overlays {j['overlays']}")
assert j["cause"] == "stopped" and j["frames"] < 3600, j
assert "saliency" not in j["overlays"].split(",") and "fovea" in j["overlays"], j["overlays"]
PY

# Headless: no DISPLAY, no window; the snapshot is the view at the asked frame.
env -u DISPLAY "$STAR" watch --seed 2 --snapshot "$tmp/s.png" --at-frame 30 --overlays fovea,objects,panel --json > "$tmp/s.json"
python3 - "$tmp/s.png" "$tmp/s.json" <<'PY'
import json, struct, sys
png = open(sys.argv[1], "rb").read()
assert png[:8] == b"\x89PNG\r\n\x1a\n"
w, h = struct.unpack(">II", png[16:24])
j = json.load(open(sys.argv[2]))
assert (w, h) == (1320, 320) and j["overlays"] == "fovea,objects,panel" and j["frames"] < 120, (w, h, j)
PY
# The oracle (the same agent on the truth) watched headless: it plays the
# seed as `play --oracle` does.
env -u DISPLAY "$STAR" watch --oracle --seed 2 --mode fixed --latency-ms 16 --max-seconds 6 --no-window --json > "$tmp/o.json"
"$STAR" play --oracle --seed 2 --mode fixed --latency-ms 16 --max-seconds 6 --json > "$tmp/op.json"
python3 - "$tmp/o.json" "$tmp/op.json" <<'PY'
import json, sys
w, p = (json.load(open(f)) for f in sys.argv[1:])
print(f"watch --oracle: {w['distance_m']} m over {w['frames']} ticks (play --oracle: {p['distance_m']} m)")
assert w["distance_m"] == p["distance_m"] and w["frames"] == p["frames"], (w, p)
PY
if env -u DISPLAY "$STAR" watch --seed 2 --max-seconds 1 2> "$tmp/e1.err" > /dev/null; then echo "FAIL: a window without a display"; exit 1; fi
grep -q "no display" "$tmp/e1.err" && [ "$(wc -l < "$tmp/e1.err")" = 1 ] || { echo "FAIL: no-display message"; cat "$tmp/e1.err"; exit 1; }
if "$STAR" watch --no-window --overlays fovea,bogus 2> "$tmp/e2.err" > /dev/null; then echo "FAIL: bogus overlay accepted"; exit 1; fi
grep -q "unknown overlay 'bogus'" "$tmp/e2.err" && [ "$(wc -l < "$tmp/e2.err")" = 1 ] || { echo "FAIL: overlay message"; cat "$tmp/e2.err"; exit 1; }
echo PASS

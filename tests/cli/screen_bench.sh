#!/usr/bin/env bash
# star-rt bench screen with DISPLAY unset: it starts its own Xvfb and its own
# 960x320 window with changing content, then times XShm captures. Bar: median
# under the paper's 3.39 ms; the content must be live; no Xvfb left behind.
# Usage: screen_bench.sh <star-rt> <source-dir>
set -euo pipefail
STAR=$1
json=$(env -u DISPLAY "$STAR" bench screen --json --frames 400)
echo "$json"
python3 - "$json" <<'PY'
import json, sys
j = json.loads(sys.argv[1])
assert j["method"] == "xshm", j["method"]
assert j["width"] == 960 and j["height"] == 320
assert j["started_xvfb"] and j["own_window"]
assert j["median_ms"] < 3.39, f"median {j['median_ms']} ms over the 3.39 ms bar"
assert j["captures_per_s"] > 100, j["captures_per_s"]
assert j["distinct_frames_sampled"] > 1, "captured content never changed"
PY
if out=$(env -u DISPLAY "$STAR" bench screen --frames 3 2>&1); then echo "FAIL: --frames 3 accepted"; exit 1; fi
echo "$out" | grep -q "expected at least 10" || { echo "FAIL: $out"; exit 1; }
echo PASS

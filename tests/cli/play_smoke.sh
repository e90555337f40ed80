#!/usr/bin/env bash
# star-rt play: both players run headless and report the figures in JSON;
# the same seed gives the same result.
set -eu
BIN="$1"
out=$("$BIN" play --game rooftop --seed 3 --json)
echo "$out" | python3 -c 'import json,sys; j=json.load(sys.stdin); assert j["player"]=="scripted", j; assert j["frames"]>0 and j["cause"] in ("fall","wall","ceiling","bomb","truncated"), j'
a=$("$BIN" play --game rooftop --seed 5 --oracle --max-distance 1500 --json)
b=$("$BIN" play --game rooftop --seed 5 --oracle --max-distance 1500 --json)
[ "$a" = "$b" ] || { echo "FAIL: same seed, different results: $a vs $b"; exit 1; }
echo "$a" | python3 -c 'import json,sys; j=json.load(sys.stdin); assert j["player"]=="oracle", j; assert j["distance_m"]>=1500, j'
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$BIN" bench game --game rooftop --frames 300 --out "$tmp/b.json" >/dev/null
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["fps"]>0 and j["p99_frame_us"]>=j["median_frame_us"]>0, j' "$tmp/b.json"
echo ok

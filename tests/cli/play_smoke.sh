#!/usr/bin/env bash
# star-rt play: every player runs headless and reports its figures in JSON;
# the same seed gives the same result (the pixel agent at fixed latency too).
set -eu
BIN="$1"
check() { python3 -c "import json,sys; j=json.loads(sys.argv[1]); $1" "$2"; }
out=$("$BIN" play --game rooftop --seed 3 --player scripted --json)
check 'assert j["player"]=="scripted", j; assert j["frames"]>0 and j["cause"] in ("fall","wall","ceiling","bomb",""), j' "$out"
a=$("$BIN" play --game rooftop --seed 5 --player planner --max-seconds 40 --json)
b=$("$BIN" play --game rooftop --seed 5 --player planner --max-seconds 40 --json)
[ "$a" = "$b" ] || { echo "FAIL: same seed, different results: $a vs $b"; exit 1; }
check 'assert j["player"]=="planner", j; assert j["distance_m"]>=1000, j' "$a"
# Wall-clock timings differ from run to run; everything else must not.
strip='import json,sys; j=json.load(sys.stdin); [j.pop(k,None) for k in list(j) if k.startswith(("agent_ms","stage_ms"))]; print(json.dumps(j,sort_keys=True))'
# The oracle (the STAR-RT program on ground truth) at fixed latency: repeatable too.
a=$("$BIN" play --game rooftop --seed 5 --oracle --mode fixed --latency-ms 8 --max-seconds 20 --json | python3 -c "$strip")
b=$("$BIN" play --game rooftop --seed 5 --oracle --mode fixed --latency-ms 8 --max-seconds 20 --json | python3 -c "$strip")
[ "$a" = "$b" ] || { echo "FAIL: oracle at fixed latency differs: $a vs $b"; exit 1; }
check 'assert j["player"]=="oracle" and j["distance_m"]>0, j' "$a"
# The pixel agent, fixed latency: bit-for-bit repeatable apart from its wall-clock timings.
a=$("$BIN" play --game rooftop --seed 2 --mode fixed --latency-ms 8 --max-seconds 8 --json | python3 -c "$strip")
b=$("$BIN" play --game rooftop --seed 2 --mode fixed --latency-ms 8 --max-seconds 8 --json | python3 -c "$strip")
[ "$a" = "$b" ] || { echo "FAIL: agent at fixed latency differs: $a vs $b"; exit 1; }
check 'assert j["player"]=="star-rt" and j["frames"]>0, j' "$a"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$BIN" bench game --game rooftop --frames 300 --out "$tmp/b.json" >/dev/null
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["fps"]>0 and j["p99_frame_us"]>=j["median_frame_us"]>0, j' "$tmp/b.json"
echo ok

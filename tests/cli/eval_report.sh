#!/usr/bin/env bash
# star-rt eval and report end to end: shards merged give the report of one run,
# --jobs does not change results, a malformed line is reported with its line
# number and skipped, duplicate seeds and bad shards are refused, every figure is drawn.
set -eu
BIN="$1"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
strip='import json,sys
for l in sys.stdin:
    j=json.loads(l)
    for k in ("agent_ms_median","agent_ms_p99","agent_ms_mean","stage_ms_median","stage_ms_p99"): j.pop(k,None)
    print(json.dumps(j,sort_keys=True))'

# Scripted pixel player at fixed latency: --jobs 2 equals --jobs 1, line for line.
"$BIN" eval --game rooftop --player scripted --mode fixed --latency-ms 8 --games 6 --seed 10 --jobs 1 --quiet --out "$tmp/j1.jsonl" >/dev/null
"$BIN" eval --game rooftop --player scripted --mode fixed --latency-ms 8 --games 6 --seed 10 --jobs 2 --quiet --out "$tmp/j2.jsonl" >/dev/null
[ "$(python3 -c "$strip" < "$tmp/j1.jsonl")" = "$(python3 -c "$strip" < "$tmp/j2.jsonl")" ] || { echo "FAIL: --jobs 2 differs from --jobs 1"; exit 1; }
[ "$(wc -l < "$tmp/j1.jsonl")" = 6 ] || { echo "FAIL: expected 6 lines"; exit 1; }

# The ground-truth planner: two shards of 10 vs one run of 20 (short games keep the test quick).
common="--game rooftop --player planner --games 20 --seed 200 --max-minutes 0.1 --quiet"
"$BIN" eval $common --jobs 2 --out "$tmp/all.jsonl" --json > "$tmp/all.json"
"$BIN" eval $common --shard 1/2 --out "$tmp/s1.jsonl" >/dev/null
"$BIN" eval $common --shard 2/2 --out "$tmp/s2.jsonl" >/dev/null
python3 - "$tmp/all.json" <<'PY'
import json,sys
j=json.load(open(sys.argv[1]))
assert j["games"]==20 and j["seed_first"]==200 and j["seed_last"]==219, j
for k in ("distance_mean_m","distance_median_m","distance_min_m","distance_max_m","causes"): assert k in j, k
PY
"$BIN" report "$tmp/all.jsonl" --out "$tmp/rep_all" --json > "$tmp/rep_all.json"
"$BIN" report "$tmp/s2.jsonl" "$tmp/s1.jsonl" --out "$tmp/rep_sh" --json > "$tmp/rep_sh.json"
python3 - "$tmp/rep_all.json" "$tmp/rep_sh.json" <<'PY'
import json,sys
a,b=(json.load(open(p)) for p in sys.argv[1:])
for j in (a,b): j.pop("files"); j.pop("report")
assert a==b, "merged shards differ from one run"
assert a["summary"]["games"]==20
PY
for f in report.md report.html stats.json score_hist.png press_hist.png causes.png; do
  [ -s "$tmp/rep_sh/$f" ] || { echo "FAIL: $f missing"; exit 1; }
done
grep -q "press_hist.png" "$tmp/rep_sh/report.html" || { echo "FAIL: html lacks figures"; exit 1; }

# A malformed line (line 3) and a truncated last line: reported with their numbers, skipped.
{ head -n 2 "$tmp/s1.jsonl"; echo '{"seed": 999, "game": "roof'; sed -n 3,9p "$tmp/s1.jsonl"; sed -n 10p "$tmp/s1.jsonl" | head -c 40; } > "$tmp/bad.jsonl"
"$BIN" report "$tmp/bad.jsonl" --out "$tmp/rep_bad" --json > "$tmp/bad.json" 2> "$tmp/bad.err"
grep -q "bad.jsonl:3: not valid JSON" "$tmp/bad.err" || { echo "FAIL: line 3 not reported"; cat "$tmp/bad.err"; exit 1; }
grep -q "bad.jsonl:11: truncated line" "$tmp/bad.err" || { echo "FAIL: line 11 not reported"; cat "$tmp/bad.err"; exit 1; }
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["summary"]["games"]==9 and len(j["skipped_lines"])==2, j["summary"]' "$tmp/bad.json"

# Duplicate seeds across files: refused with one clear line.
if "$BIN" report "$tmp/s1.jsonl" "$tmp/all.jsonl" --out "$tmp/rep_dup" 2> "$tmp/dup.err"; then echo "FAIL: duplicates accepted"; exit 1; fi
grep -q "duplicate seed 200" "$tmp/dup.err" || { echo "FAIL: no duplicate message"; cat "$tmp/dup.err"; exit 1; }

# Bad shards and modes: one line naming the value.
for bad in "--shard 0/2" "--shard 3/2" "--shard x" "--games 2 --shard 1/3" "--mode fast" "--jobs 0"; do
  if "$BIN" eval --game rooftop --oracle --games 4 --quiet $bad > /dev/null 2> "$tmp/e.err"; then echo "FAIL: accepted $bad"; exit 1; fi
  [ "$(wc -l < "$tmp/e.err")" = 1 ] || { echo "FAIL: $bad: not one line"; cat "$tmp/e.err"; exit 1; }
done
echo ok

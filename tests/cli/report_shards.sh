#!/usr/bin/env bash
# star-rt report on real eval output: two shards (--shard 1/2, 2/2) merged give
# the report of one run of all games (stats.json and report.md, once the
# wall-clock timings, which no two runs share, are taken out), for the oracle
# and for the star-rt pixel agent (whose perception tallies must merge too);
# every figure is drawn or its section says why not; malformed, mistyped and
# truncated lines are reported with their line numbers, listed in the report
# and skipped, never silently dropped.
# Usage: report_shards.sh <star-rt> <source-dir>
set -euo pipefail
BIN=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# Takes the wall-clock parts out of a report folder: stats.json without the
# timing table and agent_ms_* figures, report.md without the timing section
# and the line naming the input files.
normalise() {
  python3 - "$1" <<'PY'
import json, re, sys
d = sys.argv[1]
j = json.load(open(f"{d}/stats.json"))
j.pop("files"); j.pop("timing", None)
for k in list(j["summary"]):
    if k.startswith("agent_ms"): j["summary"].pop(k)
md = open(f"{d}/report.md").read()
md = re.sub(r"## Per-stage timing.*?(?=\n## )", "", md, flags=re.S)
md = re.sub(r"^\d+ games, seeds .*$", "", md, flags=re.M)
print(json.dumps(j, sort_keys=True))
print(md)
PY
}

check_shards() {  # player-args games seed minutes tag
  local args=$1 games=$2 seed=$3 minutes=$4 tag=$5
  local common="--game rooftop $args --mode fixed --games $games --seed $seed --max-minutes $minutes --quiet"
  "$BIN" eval $common --jobs 2 --out "$tmp/$tag-all.jsonl" > /dev/null
  "$BIN" eval $common --shard 1/2 --out "$tmp/$tag-s1.jsonl" > /dev/null
  "$BIN" eval $common --shard 2/2 --out "$tmp/$tag-s2.jsonl" > /dev/null
  [ "$(cat "$tmp/$tag-s1.jsonl" "$tmp/$tag-s2.jsonl" | wc -l)" = "$games" ] || { echo "FAIL: $tag: shards do not add up"; exit 1; }
  "$BIN" report "$tmp/$tag-all.jsonl" --out "$tmp/$tag-rep-all" > /dev/null
  "$BIN" report "$tmp/$tag-s2.jsonl" "$tmp/$tag-s1.jsonl" --out "$tmp/$tag-rep-sh" > /dev/null
  normalise "$tmp/$tag-rep-all" > "$tmp/$tag-a.txt"
  normalise "$tmp/$tag-rep-sh" > "$tmp/$tag-b.txt"
  if ! cmp -s "$tmp/$tag-a.txt" "$tmp/$tag-b.txt"; then
    echo "FAIL: $tag: merged shards differ from one run"; diff "$tmp/$tag-a.txt" "$tmp/$tag-b.txt" | head -20; exit 1
  fi
  grep -q "$games games, seeds $seed to $((seed + games - 1))" "$tmp/$tag-rep-sh/report.md" || { echo "FAIL: $tag: games line"; exit 1; }
  for f in report.md report.html stats.json score_hist.png press_hist.png timing.png causes.png jump_model.png; do
    [ -s "$tmp/$tag-rep-sh/$f" ] || { echo "FAIL: $tag: $f missing"; exit 1; }
  done
}

# The oracle (ground-truth perception, same program): 20 short games.
check_shards "--oracle" 20 300 0.05 oracle
# Its report says why detection and speed figures are missing.
[ "$(grep -c "^Not measured: these results carry no" "$tmp/oracle-rep-sh/report.md")" = 2 ] || { echo "FAIL: oracle: no 'not measured' notes"; exit 1; }
# The pixel agent: 2 very short games at a fixed 40 ms, with perception tallies.
check_shards "--player star-rt --latency-ms 40" 2 7 0.04 star
for f in detection.png speed_error.png; do [ -s "$tmp/star-rep-sh/$f" ] || { echo "FAIL: star: $f missing"; exit 1; }; done
python3 - "$tmp/star-rep-all/stats.json" "$tmp/star-all.jsonl" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
lines = [json.loads(l) for l in open(sys.argv[2])]
assert j["detection"]["frames"] == sum(l["perception"]["frames"] for l in lines) > 0, j["detection"]
assert j["speed_error"]["n"] == sum(l["perception"].get("speed_n", 0) for l in lines), j["speed_error"]
PY

# Bad lines in a shard: line 3 not JSON, line 6 a mistyped field, the last (11) cut off mid-write.
s1=$tmp/oracle-s1.jsonl
{ sed -n 1,2p "$s1"; echo '{"seed": 999, "game": "roof'; sed -n 3,4p "$s1"
  sed -n 5p "$s1" | sed 's/"frames":[0-9]*/"frames":"many"/'; sed -n 6,9p "$s1"; sed -n 10p "$s1" | head -c 60; } > "$tmp/bad.jsonl"
"$BIN" report "$tmp/bad.jsonl" "$tmp/oracle-s2.jsonl" --out "$tmp/rep-bad" --json > "$tmp/bad.json" 2> "$tmp/bad.err"
cat "$tmp/bad.err"
[ "$(wc -l < "$tmp/bad.err")" = 3 ] || { echo "FAIL: expected 3 reported lines"; exit 1; }
grep -q "bad.jsonl:3: not valid JSON (skipped)" "$tmp/bad.err" || { echo "FAIL: line 3"; exit 1; }
grep -q "bad.jsonl:6: field 'frames': \"many\" (expected an integer >= 0) (skipped)" "$tmp/bad.err" || { echo "FAIL: line 6"; exit 1; }
grep -q "bad.jsonl:11: truncated line" "$tmp/bad.err" || { echo "FAIL: line 11"; exit 1; }
python3 - "$tmp/bad.json" "$tmp/rep-bad/report.md" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
md = open(sys.argv[2]).read()
# 11 lines: 8 good + 3 bad in the first file, 10 good in the second.
assert j["summary"]["games"] == 18 and len(j["skipped_lines"]) == 3, (j["summary"]["games"], j["skipped_lines"])
assert "Skipped lines (malformed or truncated):" in md and "bad.jsonl:6:" in md, md[:600]
PY
echo PASS

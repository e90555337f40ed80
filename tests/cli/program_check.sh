#!/usr/bin/env bash
# star-rt program check: the shipped program is valid; a misspelt predicate is
# refused with file:line and one line on stderr; a missing file is one clear line.
set -u
BIN="$1"; SRC="$2"
fail=0
"$BIN" program check "$SRC/data/programs/rooftop.yaml" | grep -q "OK" || { echo "FAIL: shipped program not OK"; fail=1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
sed 's/roof_end_in_fovea/roof_edn_in_fovea/' "$SRC/data/programs/rooftop.yaml" > "$tmp/bad.yaml"
out=$("$BIN" program check "$tmp/bad.yaml" 2>&1); rc=$?
[ $rc -ne 0 ] || { echo "FAIL: bad program accepted"; fail=1; }
echo "$out" | grep -Eq "bad.yaml:[0-9]+: unknown predicate 'roof_edn_in_fovea'" || { echo "FAIL: message: $out"; fail=1; }
err=$("$BIN" program check "$tmp/missing.yaml" 2>&1 >/dev/null); rc=$?
[ $rc -ne 0 ] && [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || { echo "FAIL: missing file: rc=$rc '$err'"; fail=1; }
exit $fail

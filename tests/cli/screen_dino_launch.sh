#!/usr/bin/env bash
# star-rt launch dino with DISPLAY unset: starts its own Xvfb and Debian's
# Chromium on chrome://dino, prints the window id and pids; the window is
# captured through the screen adapter, then everything is stopped. Bad input
# (Chromium missing, a display that does not answer) gives one line, rc != 0,
# and leaves nothing behind.
# Usage: screen_dino_launch.sh <star-rt> <source-dir>
set -euo pipefail
STAR=$1
fail() { echo "FAIL: $*"; exit 1; }
alive() { local s; s=$(ps -o stat= -p "$1" 2>/dev/null) || return 1; [[ "$s" != Z* ]]; }  # zombies are gone
profiles() { local n=0 d; for d in /tmp/star-rt-chromium-*; do [ -e "$d" ] && n=$((n + 1)); done; echo $n; }
profiles_before=$(profiles)

if out=$(env -u DISPLAY "$STAR" launch dino --chromium /nonexistent/chromium 2>&1); then fail "ran without chromium"; fi
[ "$(echo "$out" | wc -l)" = 1 ] || fail "more than one line: $out"
echo "$out" | grep -q "not found" || fail "$out"
if out=$(DISPLAY=:4998 "$STAR" launch dino 2>&1); then fail "ran on a dead display"; fi
[ "$(echo "$out" | wc -l)" = 1 ] || fail "more than one line: $out"
echo "$out" | grep -q ":4998" || fail "$out"
[ "$(profiles)" = "$profiles_before" ] || fail "a profile dir was left behind"

command -v chromium >/dev/null || fail "chromium is not installed (scripts/setup.sh installs it)"
json=$(env -u DISPLAY timeout 120 "$STAR" launch dino --json)
echo "$json"
read -r display wid cpid xpid profile < <(python3 -c '
import json, sys
j = json.loads(sys.argv[1])
print(j["display"], j["window"], j["chromium_pid"], j["xvfb_pid"], j["profile_dir"])' "$json")
cleanup() { kill -- "-$cpid" 2>/dev/null || true; sleep 0.5; kill "$xpid" 2>/dev/null || true; rm -rf "$profile"; }
trap cleanup EXIT
echo "$json" | grep -q '"started_xvfb":true' || fail "expected its own Xvfb"
echo "$json" | grep -q 'dino' || fail "title does not name the dino page"
cap=$(DISPLAY=$display "$STAR" capture --window "id:$wid" --out "$profile/dino.png" --json)
echo "$cap"
echo "$cap" | grep -q '"width":1200' || fail "window size"
echo "$cap" | grep -q '"method":"xshm"' || fail "XShm not used"
cleanup
trap - EXIT
for _ in $(seq 50); do alive "$cpid" || alive "$xpid" || break; sleep 0.1; done
alive "$cpid" && fail "chromium still running"
alive "$xpid" && fail "Xvfb still running"
echo PASS

#!/usr/bin/env bash
# Runs a command under a private Xvfb on a free display (:97 and up) and stops
# the server afterwards, whatever happens: the X tests use it so that they run
# with DISPLAY unset (CI) and leave no server behind.
#   scripts/with-xvfb.sh [-s WxH] command args...
set -euo pipefail
size=1280x720
if [ "${1:-}" = "-s" ]; then size=$2; shift 2; fi
[ $# -gt 0 ] || { echo "usage: with-xvfb.sh [-s WxH] command..." >&2; exit 2; }
command -v Xvfb >/dev/null || { echo "with-xvfb: Xvfb not found (expected Debian's xvfb package)" >&2; exit 1; }
for n in $(seq 97 199); do
  [ -e /tmp/.X$n-lock ] || [ -e /tmp/.X11-unix/X$n ] && continue
  fifo=$(mktemp -u /tmp/with-xvfb.XXXXXX)
  mkfifo "$fifo"
  exec 7<>"$fifo"
  rm -f "$fifo"
  # Xvfb writes the display number to fd 7 once it accepts clients.
  Xvfb ":$n" -screen 0 "${size}x24" -nolisten tcp -noreset -displayfd 7 >/dev/null 2>&1 &
  xpid=$!
  ready=0
  for _ in $(seq 100); do  # up to 10 s; a rival that took :$n makes ours exit at once
    if read -r -t 0.1 _got <&7; then ready=1; break; fi
    kill -0 "$xpid" 2>/dev/null || break
  done
  if [ $ready = 1 ] && kill -0 "$xpid" 2>/dev/null; then
    exec 7>&-
    trap 'kill $xpid 2>/dev/null; wait $xpid 2>/dev/null || true' EXIT
    rc=0
    DISPLAY=":$n" "$@" || rc=$?
    exit $rc
  fi
  exec 7>&-
  kill "$xpid" 2>/dev/null || true
  wait "$xpid" 2>/dev/null || true
done
echo "with-xvfb: no free display between :97 and :199" >&2
exit 1

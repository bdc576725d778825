#!/usr/bin/env bash
# Runs inside xvfb-run: starts the app in a window, resizes it several times (down to 1 x 1 and back),
# steps through every output mode and both layouts with the keys, drives the simulated hand, quits with Esc, and checks that it survived each size and exits 0 with no validation message.
set -euo pipefail
airclay="$1"
log="$(mktemp)"
"$airclay" run --size 640x480 2>"$log" &
pid=$!
source "$(dirname "$0")/wait_for_window.sh"
for size in "1024 600" "320 200" "1 1" "800 800"; do
  xdotool windowsize "$wid" $size
  sleep 0.7
  kill -0 "$pid" 2>/dev/null || { echo "airclay died after resizing to $size"; cat "$log"; exit 1; }
done
# Every output mode and both layouts, each toggle a frame or more apart, never recreating the device.
for key in m m m m m m m m l l Tab Tab x v h 1 space 2 3 Left 4 a 5 space h; do
  xdotool key --window "$wid" "$key"
  sleep 0.3
  kill -0 "$pid" 2>/dev/null || { echo "airclay died after key $key"; cat "$log"; exit 1; }
done
xdotool key --window "$wid" Escape
status=0
wait "$pid" || status=$?
cat "$log"
if grep -q "validation" "$log"; then echo "validation messages while resizing"; exit 1; fi
exit "$status"

#!/usr/bin/env bash
# Runs inside xvfb-run: the sketch tool. A network file's strokes drawn in the window (--sketch) close
# into the box's six faces; then, with the mouse, I turns sketching on, a loop drawn with the left
# button becomes a curve network of four curves and one face and its surface, alt + click in its
# middle picks that face as a loop to skin, Ctrl+Z takes the loop back, and the window goes on drawing.
set -euo pipefail
airclay="$1"
assets="$(cd "$(dirname "$0")/../../assets" && pwd)"
dir="$(mktemp -d)"
"$airclay" run --size 640x480 --frames 240 --sketch "$assets/sketch/box-sharp.json" 2>"$dir/replay.log"
cat "$dir/replay.log"
grep -q "sketch: surface updated: 12 curves, 6 faces" "$dir/replay.log" || { echo "the box did not close"; exit 1; }
if grep -q -i "validation" "$dir/replay.log"; then echo "validation messages"; exit 1; fi

echo '{"objects": [], "settings": {}}' >"$dir/empty.json"
log="$dir/log"
"$airclay" run "$dir/empty.json" --size 800x600 2>"$log" &
pid=$!
source "$(dirname "$0")/wait_for_window.sh"
sleep 1
xdotool key --window "$wid" i
sleep 0.3
eval "$(xdotool getwindowgeometry --shell "$wid")"
cx=$((X + 400)); cy=$((Y + 300))
xdotool mousemove $((cx + 120)) $cy
xdotool mousedown 1
for a in $(seq 0 5 360); do
  x=$(awk -v a="$a" -v c="$cx" 'BEGIN { printf "%d", c + 120 * cos(a * 3.14159265 / 180) }')
  y=$(awk -v a="$a" -v c="$cy" 'BEGIN { printf "%d", c + 120 * sin(a * 3.14159265 / 180) }')
  xdotool mousemove "$x" "$y"
  sleep 0.01
done
xdotool mouseup 1
for _ in $(seq 100); do grep -q "surface updated" "$log" && break; sleep 0.1; done
# Alt + click in the loop's middle picks its face as a loop to skin (a little right of the centre: the
# view panel's edge, and ImGui's grab margin round it, reach the centre).
xdotool mousemove $((cx + 40)) $((cy + 20))
xdotool keydown alt
sleep 0.2
xdotool click 1
sleep 0.2
xdotool keyup alt
for _ in $(seq 50); do grep -q "picked for skinning" "$log" && break; sleep 0.1; done
xdotool key --window "$wid" ctrl+z
for _ in $(seq 50); do grep -q "sketch: no curves" "$log" && break; sleep 0.1; done
xdotool key --window "$wid" Escape
wait "$pid"
cat "$log"
grep -q "sketch: on" "$log" || { echo "I did not turn sketching on"; exit 1; }
grep -q "sketch: surface updated: 4 curves, 1 faces" "$log" || { echo "the drawn loop made no surface"; exit 1; }
grep -q "sketch: no curves" "$log" || { echo "Ctrl+Z did not take the loop back"; exit 1; }
grep -q "loop of 4 sides picked for skinning (2 of 2)" "$log" || { echo "alt + click picked no loop"; exit 1; }
if grep -q -i "validation" "$log"; then echo "validation messages"; exit 1; fi
echo "sketching in the window ok"

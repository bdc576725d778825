#!/usr/bin/env bash
# Runs inside xvfb-run: two overlapping objects, Ctrl+A selects both, J computes the Boolean in the
# background while the window keeps drawing, J shows the next result (the intersection), Enter applies
# it, Ctrl+S saves the scene: it then holds one object, the intersection.
set -euo pipefail
airclay="$1"
assets="$(cd "$(dirname "$0")/../../assets" && pwd)"
dir="$(mktemp -d)"
cat >"$dir/two.json" <<JSON
{"objects": [
 {"name": "left", "mesh": "$assets/cube.obj", "translation": [0, 0, 0], "rotation": [1, 0, 0, 0], "scale": [1, 1, 1], "color": [0.85, 0.45, 0.3]},
 {"name": "right", "mesh": "$assets/ball.obj", "translation": [40, 20, 25], "rotation": [1, 0, 0, 0], "scale": [0.6, 0.6, 0.6], "color": [0.35, 0.65, 0.85]}
], "settings": {}}
JSON
log="$dir/log"
"$airclay" run "$dir/two.json" --size 800x600 2>"$log" &
pid=$!
source "$(dirname "$0")/wait_for_window.sh"
sleep 1
xdotool key --window "$wid" ctrl+a
sleep 0.5
xdotool key --window "$wid" j
# Until the background job is done (a fixed 3 s was not always enough under load: the second J then
# came while it was computing and was ignored).
for _ in $(seq 300); do grep -q "results ready" "$log" && break; sleep 0.1; done
sleep 0.5
xdotool key --window "$wid" j
sleep 0.5
xdotool key --window "$wid" Return
sleep 0.5
xdotool key --window "$wid" ctrl+s
sleep 1
xdotool key --window "$wid" Escape
wait "$pid"
cat "$log"
grep -q "Boolean: applied the intersection" "$log" || { echo "the intersection was not applied"; exit 1; }
# The saved scene holds one object, the intersection (checked without tools the setup does not install).
names="$(grep -o '"name": *"[^"]*"' "$dir/two.json" | sed 's/"name": *//')"
[ "$names" = '"left & right"' ] || { echo "the saved scene holds $names, not the intersection alone"; exit 1; }
echo "boolean in the window ok: $names"

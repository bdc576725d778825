#!/usr/bin/env bash
# Runs inside xvfb-run: the simulated hand at 10 frames a second (--max-fps 10) captures the cube,
# scales it up with a circle (O) and lets go: the saved cube is larger. The recognisers are handed the
# frames a 120 Hz sensor would give between two of the window's, so the circle is seen whole.
source "$(dirname "$0")/document_helpers.sh"
cat >"$dir/cube.json" <<JSON
{"objects": [{"name": "cube", "mesh": "$assets/cube.obj", "translation": [0, 0, 0], "rotation": [1, 0, 0, 0], "scale": [1, 1, 1]}], "settings": {}}
JSON
start "$dir/cube.json" --max-fps 10
wait_title "cube.json "
eval "$(xdotool getwindowgeometry --shell "$wid")"
# The window spans the working volume: 400 mm across, 450 mm up; the cube's box is 0-60 mm above
# the floor, which lies 200 mm above the sensor: the fingertip at half width, 230 mm up is inside.
xdotool mousemove $((X + WIDTH / 2)) $((Y + HEIGHT - HEIGHT * 230 / 450))
key h
sleep 0.5
key space
sleep 0.5
key o
sleep 2
key space
wait_title "(undo: "
key ctrl+s
wait_log "saved $dir/cube.json"
scale="$(tr -d ' \n' <"$dir/cube.json" | grep -o '"scale":\[[^,]*' | sed 's/.*\[//')"
awk -v s="$scale" 'BEGIN { exit !(s > 1.1) }' || fail "the circle did not scale the cube up: scale $scale"
key h
key Escape
wait_exit
echo "the simulated hand's circle at 10 frames a second scaled the cube by $scale"

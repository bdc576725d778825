#!/usr/bin/env bash
# Runs inside xvfb-run: the Object panel's numbers. With the cube selected, a click in its position x
# field, 25 typed and Enter move it to x = 25 mm as one step (Ctrl+Z takes it back); 45 typed in the
# rotation's y field turns it 45 degrees about y.
source "$(dirname "$0")/document_helpers.sh"
cat >"$dir/cube.json" <<JSON
{"objects": [{"name": "cube", "mesh": "$assets/cube.obj", "translation": [0, 0, 0], "rotation": [1, 0, 0, 0], "scale": [1, 1, 1]}], "settings": {}}
JSON
saves=0
saved() { key ctrl+s; wait_log_count "saved $dir/cube.json" "$((++saves))"; tr -d ' \n' <"$dir/cube.json"; }
press() { xdotool keydown "$1"; sleep 0.15; xdotool keyup "$1"; sleep 0.3; }  # held across frames: ImGui sees it
start "$dir/cube.json"
wait_title "cube.json "
eval "$(xdotool getwindowgeometry --shell "$wid")"
key ctrl+a
sleep 0.5
# The panel's first row of fields, at the top right of the 800 x 600 window (screenshot-measured).
xdotool mousemove $((X + 480)) $((Y + 63)) click 1
sleep 0.3
xdotool type --delay 50 "25"
if [ -n "${AIRCLAY_SCREENSHOTS:-}" ] && command -v import >/dev/null; then import -window root "$AIRCLAY_SCREENSHOTS/object_typed.png"; fi
press Return
wait_title "(undo: set the transform)"
saved | grep -qF '"translation":[25.0,0.0,0.0]' || fail "the position field did not move the cube: $(tr -d ' \n' <"$dir/cube.json")"
key ctrl+z
wait_title "(undo: select)"
saved | grep -qF '"translation":[0.0,0.0,0.0]' || fail "Ctrl+Z did not take the typed position back"
xdotool mousemove $((X + 560)) $((Y + 86)) click 1
sleep 0.3
xdotool type --delay 50 "45"
press Return
wait_title "(undo: set the transform)"
saved | grep -qF '"rotation":[0.9238795325112867,0.0,0.3826834323650898,0.0]' || fail "the rotation field did not turn the cube 45 degrees about y: $(tr -d ' \n' <"$dir/cube.json")"
key Escape
wait_exit
echo "object panel ok"

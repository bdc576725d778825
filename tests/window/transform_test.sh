#!/usr/bin/env bash
# Runs inside xvfb-run: moving, turning and scaling with mouse and keys, Blender's way. G X 20 Enter
# moves 20 mm along X, R Z 90 Enter turns a quarter about Z, S 2 Enter doubles, each one undoable
# step; Ctrl+Z takes the scale back; G with the mouse and Esc puts the cube back; G with Ctrl held
# snaps to the grid; a right click cancels. Each result is read from the scene saved with Ctrl+S.
source "$(dirname "$0")/document_helpers.sh"
cat >"$dir/cube.json" <<JSON
{"objects": [{"name": "cube", "mesh": "$assets/cube.obj", "translation": [0, 0, 0], "rotation": [1, 0, 0, 0], "scale": [1, 1, 1]}], "settings": {}}
JSON
saved() { tr -d ' \n' <"$dir/cube.json"; }
expect() {  # $1: a field as it is written compactly, e.g. "translation":[20.0,0.0,0.0]
  key ctrl+s
  wait_log_count "saved $dir/cube.json" "$((++saves))"
  saved | grep -qF -- "$1" || fail "the saved scene does not hold $1: $(saved)"
}
saves=0
start "$dir/cube.json"
wait_title "cube.json "
eval "$(xdotool getwindowgeometry --shell "$wid")"
centre() { xdotool mousemove $((X + WIDTH / 2 - 100)) $((Y + HEIGHT / 2 + 40)); sleep 0.3; }
centre
key ctrl+a
key g
wait_log "Move"
key x
key 2
key 0
key Return
wait_log "Move along X (world): 20.0, 0.0, 0.0 mm: done"
wait_title "(undo: move)"
expect '"translation":[20.0,0.0,0.0]'
key r
key z
key 9
key 0
key Return
wait_log "Rotate about Z (world): 90.0 degrees: done"
expect '"rotation":[0.7071067811865476,0.0,0.0,0.7071067811865475]'
key s
key 2
key Return
wait_log "Scale: x 2, 2, 2: done"
expect '"scale":[2.0,2.0,2.0]'
key ctrl+z
wait_title "(undo: rotate)"
expect '"scale":[1.0,1.0,1.0]'
# The mouse moves it; Esc puts it back. (The turn was about the cube's centre, so its origin moved.)
translation() { saved | grep -o '"translation":\[[^]]*\]'; }
before="$(translation)"
centre
key g
xdotool mousemove_relative 120 30
sleep 0.4
key Escape
wait_log "cancelled"
expect "$before"
# Ctrl held: the move snaps to the grid's spacing (20 mm for this scene); a left click keeps it.
centre
key g
key x
xdotool keydown ctrl
xdotool mousemove_relative 173 0
sleep 0.4
xdotool click 1
xdotool keyup ctrl
wait_log_count "Move along X (world).*: done" 2
expect '"translation":['
x="$(translation | sed 's/.*\[//; s/,.*//')"
x0="$(echo "$before" | sed 's/.*\[//; s/,.*//')"
[ "$x" != "$x0" ] || fail "the mouse did not move the cube"
awk -v x="$x" -v x0="$x0" 'BEGIN { r = (x - x0) / 20; exit !(r == int(r)) }' || fail "the snapped move went from x $x0 to $x, not a multiple of 20 mm"
# A right click cancels.
centre
key g
xdotool mousemove_relative 60 0
sleep 0.3
xdotool click 3
wait_log_count "cancelled" 2
key Escape
wait_exit
echo "transforms ok (snapped to x = $x mm)"

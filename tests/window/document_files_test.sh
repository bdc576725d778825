#!/usr/bin/env bash
# Runs inside xvfb-run: Export (Ctrl+E), Import (Ctrl+I) and Open (Ctrl+O) through the in-window file
# dialog; Open with unsaved changes asks first; a file opened from glTF saves as a scene beside it;
# a sketch's curves are saved with the scene and come back with it.
source "$(dirname "$0")/document_helpers.sh"
write_two_objects "$dir/two.json"
start "$dir/two.json"
wait_title "two.json "
# The mouse: Open's dialog lists the scene's folder, where two.json is the only file (the first row of
# the listing in an 800 x 600 window, screenshot-measured); a double click on it opens it.
eval "$(xdotool getwindowgeometry --shell "$wid")"
key ctrl+o
sleep 0.6
xdotool mousemove $((X + 105)) $((Y + 142))
sleep 0.6
if [ -n "${AIRCLAY_SCREENSHOTS:-}" ] && command -v import >/dev/null; then import -window root "$AIRCLAY_SCREENSHOTS/open_dialog.png"; fi
# Clicks 0.15 s apart: inside ImGui's 0.3 s double-click time, each in a frame of its own.
xdotool click --repeat 2 --delay 150 1
wait_log "opened $dir/two.json"
key ctrl+e
type_text "$dir/both.glb"
key Return
wait_log "exported 2 object(s) to $dir/both.glb"
"$airclay" info "$dir/both.glb" --json | grep -q '"closed":true' || fail "the exported glTF does not read back closed"
# A path that cannot be taken is said in the dialog, which stays open.
key ctrl+i
type_text "$dir/missing.obj"
key Return
key Escape
grep -q "imported" "$log" && fail "a missing file was imported"
key ctrl+i
type_text "$assets/torus.obj"
key Return
wait_log "imported 1 object(s) from $assets/torus.obj"
wait_title 'two.json\*'
# Open with the import unsaved: asked first; Discard, then the dialog.
key ctrl+o
key d
type_text "$dir/both.glb"
key Return
wait_log "opened $dir/both.glb"
wait_title "both.glb (not saved as a scene) "
key ctrl+s
wait_log "choose where (Save As)"
key Return
wait_log "saved $dir/both.json"
key Escape
wait_exit
[ "$(grep -c '"name"' "$dir/both.json")" = 2 ] || fail "both.json does not hold the two exported objects"
grep -q "torus" "$dir/two.json" && fail "the discarded import was saved"
grep -q "\"$dir/both.glb\"" "$XDG_CONFIG_HOME/airclay/config.json" || fail "the recent files do not hold both.glb"

# A sketch is part of its scene: the curves are saved with it and come back when it is opened.
echo '{"objects": [], "settings": {}}' >"$dir/sketched.json"
start "$dir/sketched.json" --sketch "$assets/sketch/box-sharp.json"
wait_log "sketch: surface updated: 12 curves, 6 faces" 60
wait_title 'sketched.json\*'
key ctrl+s
wait_log "saved $dir/sketched.json"
key Escape
wait_exit
grep -q '"sketch"' "$dir/sketched.json" || fail "the sketch's curves were not saved with the scene"
start "$dir/sketched.json"
wait_log "sketch: the scene's 12 curves"
wait_log "sketch: surface updated: 12 curves, 6 faces" 30
title | grep -q '\*' && fail "a sketched scene just opened shows unsaved changes"
key Escape
wait_exit
echo "files ok"

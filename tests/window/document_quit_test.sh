#!/usr/bin/env bash
# Runs inside xvfb-run: unsaved changes show as "*" in the title and are asked about before the
# window closes, by Q, Escape or the close button: Cancel keeps everything, Discard quits and writes
# nothing, Save writes the scene file and quits.
source "$(dirname "$0")/document_helpers.sh"
write_two_objects "$dir/two.json"
before="$(md5sum <"$dir/two.json")"

start "$dir/two.json"
wait_title "two.json "
title | grep -q '\*' && fail "a scene just opened shows unsaved changes"
key ctrl+a
key Delete
wait_title 'two.json\*'
# Cancel, from Q and from the close button: the window stays, the changes too.
key q
key c
still_running
title | grep -q 'two.json\*' || fail "Cancel lost the changes"
"$close_window" "$wid"
sleep 0.5
key Escape
still_running
[ "$(ls "$autosaves")" ] || fail "no autosave of the unsaved changes"
# Discard: quits, the file as it was, the autosave gone.
key q
key d
wait_exit
[ "$(md5sum <"$dir/two.json")" = "$before" ] || fail "Discard changed the scene file"
[ -z "$(ls "$autosaves")" ] || fail "the autosave stayed after a Discard"

# Save: writes the scene (both objects removed) and quits.
start "$dir/two.json"
wait_title "two.json "
key ctrl+a
key Delete
wait_title 'two.json\*'
"$close_window" "$wid"
sleep 0.5
key s
wait_exit
grep -q '"objects": \[\]' "$dir/two.json" || fail "Save did not write the scene: $(cat "$dir/two.json")"
grep -q "saved $dir/two.json" "$log" || fail "Save did not say where it wrote"
echo "quit prompt ok"

#!/usr/bin/env bash
# Runs inside xvfb-run: Ctrl+S on the shipped default scene never writes into the installation: it
# opens Save As, proposing the current folder; the path typed there is written and becomes the
# document, which Ctrl+S then saves to again. The shipped file stays as it was.
source "$(dirname "$0")/document_helpers.sh"
shipped="$assets/default_scene.json"
before="$(md5sum <"$shipped")"
cd "$dir"
start
wait_title "default_scene.json "
key ctrl+a
key Delete
wait_title 'default_scene.json\*'
key ctrl+s
wait_log "is shipped with airclay"
type_text "$dir/mine.json"
key Return
wait_log "saved $dir/mine.json"
wait_title 'mine.json '
title | grep -q '\*' && fail "saved, but the title still shows unsaved changes"
[ "$(md5sum <"$shipped")" = "$before" ] || fail "the shipped scene was written"
grep -q '"objects": \[\]' "$dir/mine.json" || fail "mine.json is not the edited scene"
# Save As to a file that exists asks first: N keeps it, then Y replaces it.
key ctrl+z
wait_title 'mine.json\*'
key ctrl+shift+s
type_text "$dir/mine.json"
key Return
key n
grep -q '"objects": \[\]' "$dir/mine.json" || fail "N replaced the file"
key Return
key y
wait_log_count "saved $dir/mine.json" 2
grep -q '"name": "torus"' "$dir/mine.json" || fail "Y did not replace the file"
key Escape
wait_exit
[ "$(md5sum <"$shipped")" = "$before" ] || fail "the shipped scene was written"
echo "save as ok"

#!/usr/bin/env bash
# Runs inside xvfb-run: the keys come from one table with modifiers matched exactly: Ctrl+Z undoes,
# Y alone only toggles the curvature colours, Ctrl+Y redoes; ? shows the list of keys (a screenshot
# of it is kept in $AIRCLAY_SCREENSHOTS when that is set).
source "$(dirname "$0")/document_helpers.sh"
write_two_objects "$dir/two.json"
start "$dir/two.json"
wait_title "two.json "
key ctrl+a
key Delete
wait_title "(undo: remove 2 objects)"
key ctrl+z
wait_title 'two.json   \[mono, single\]   (undo: select)'
key y
sleep 0.5
title | grep -q "(undo: select)" || fail "Y changed the history: $(title)"
key ctrl+y
wait_title "(undo: remove 2 objects)"
key ctrl+z
key ctrl+shift+z
wait_title "(undo: remove 2 objects)"
key ctrl+z
wait_title 'two.json   '
key question
wait_log "keys: the list of"
if [ -n "${AIRCLAY_SCREENSHOTS:-}" ] && command -v import >/dev/null; then import -window root "$AIRCLAY_SCREENSHOTS/keys_help.png"; fi
key question
key Escape
wait_exit
echo "keys ok"

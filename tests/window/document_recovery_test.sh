#!/usr/bin/env bash
# Runs inside xvfb-run: a window killed with SIGKILL right after a Boolean is applied loses nothing:
# `airclay run --recover` brings the work back without asking, the next plain start offers it (R
# recovers); both, saved, equal the same edit saved by a window that was not killed.
source "$(dirname "$0")/document_helpers.sh"
edit() {  # the Boolean of the two objects, the intersection applied
  key ctrl+a
  key j
  wait_log "results ready"
  key j
  key Return
  wait_log "Boolean: applied the intersection"
}
objects() { sed -n '/"objects"/,/"settings"/p' "$1"; }
mkdir "$dir/reference" "$dir/killed"
write_two_objects "$dir/reference/two.json"
write_two_objects "$dir/killed/two.json"

# The reference: the same edit, saved.
start "$dir/reference/two.json"
edit
key ctrl+s
wait_log "saved"
key Escape
wait_exit

# Killed once the autosave holds the edit: --recover takes it back, Ctrl+S saves it where it belongs.
start "$dir/killed/two.json"
edit
for _ in $(seq 100); do grep -qs 'left & right' "$autosaves"/*/scene.json && break; sleep 0.1; done
grep -qs 'left & right' "$autosaves"/*/scene.json || fail "the autosave never held the Boolean"
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
start --recover
wait_log "recovered the work autosaved at"
wait_title 'two.json\* (recovered)'
key ctrl+s
wait_log "saved $dir/killed/two.json"
key Escape
wait_exit
[ -z "$(ls "$autosaves")" ] || fail "autosaves left after the recovered work was saved: $(ls "$autosaves")"
[ "$(objects "$dir/killed/two.json")" = "$(objects "$dir/reference/two.json")" ] || fail "the recovered scene differs: $(diff <(objects "$dir/killed/two.json") <(objects "$dir/reference/two.json"))"
cmp "$dir/killed/two-left___right.off" "$dir/reference/two-left___right.off" || fail "the recovered mesh differs"

# Killed again: a plain start offers the work; R recovers it.
write_two_objects "$dir/killed/two.json"
start "$dir/killed/two.json"
edit
for _ in $(seq 100); do grep -qs 'left & right' "$autosaves"/*/scene.json && break; sleep 0.1; done
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
start "$dir/killed/two.json"
wait_log "did not close properly"
key r
wait_title 'two.json\* (recovered)'
key ctrl+s
wait_log "saved $dir/killed/two.json"
key Escape
wait_exit
[ "$(objects "$dir/killed/two.json")" = "$(objects "$dir/reference/two.json")" ] || fail "the offered recovery differs"
"$airclay" run --recover --headless --frames 1 --out "$dir/frames" 2>"$dir/none.log" && fail "--recover with nothing left succeeded"
grep -q "nothing to recover" "$dir/none.log" || fail "--recover with nothing to recover did not say so: $(cat "$dir/none.log")"
echo "recovery ok"

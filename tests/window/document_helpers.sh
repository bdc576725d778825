# Sourced by the document window tests: a private state and config folder (autosaves, recent files),
# a scene of two overlapping objects, and helpers that wait for what the window shows instead of
# sleeping a fixed time (under load a frame can take a second).
set -euo pipefail
airclay="$1"
close_window="$2"
assets="$(cd "$(dirname "$0")/../../assets" && pwd)"
dir="$(mktemp -d)"
export XDG_STATE_HOME="$dir/state" XDG_CONFIG_HOME="$dir/config"
autosaves="$XDG_STATE_HOME/airclay/autosave"
runs=0

write_two_objects() {  # $1: the scene file
  cat >"$1" <<JSON
{"objects": [
 {"name": "left", "mesh": "$assets/cube.obj", "translation": [0, 0, 0], "rotation": [1, 0, 0, 0], "scale": [1, 1, 1], "color": [0.85, 0.45, 0.3]},
 {"name": "right", "mesh": "$assets/ball.obj", "translation": [40, 20, 25], "rotation": [1, 0, 0, 0], "scale": [0.6, 0.6, 0.6], "color": [0.35, 0.65, 0.85]}
], "settings": {}}
JSON
}

start() {  # starts airclay run "$@" with its log in $log; sets $pid and $wid
  runs=$((runs + 1))
  log="$dir/log.$runs"
  "$airclay" run "$@" --size 800x600 2>"$log" &
  pid=$!
  source "$(dirname "$0")/wait_for_window.sh"
}

fail() {
  echo "FAILED: $*"
  echo "--- log $log"; cat "$log"
  kill "$pid" 2>/dev/null || true
  exit 1
}

title() { xdotool getwindowname "$wid" 2>/dev/null || true; }
wait_title() {  # $1: a grep pattern the title must come to match
  for _ in $(seq 100); do title | grep -q -- "$1" && return 0; sleep 0.1; done
  fail "the title never matched '$1' (it is '$(title)')"
}
wait_log() {  # $1: a grep pattern, $2: seconds (default 10)
  for _ in $(seq $((${2:-10} * 10))); do grep -q -- "$1" "$log" && return 0; sleep 0.1; done
  fail "the log never said '$1'"
}
wait_log_count() {  # $1: a grep pattern, $2: how many lines must match
  for _ in $(seq 100); do [ "$(grep -c -- "$1" "$log")" -ge "$2" ] && return 0; sleep 0.1; done
  fail "the log never said '$1' $2 times"
}
key() { xdotool key --window "$wid" "$@"; sleep 0.4; }
type_text() { xdotool type --window "$wid" --delay 20 "$1"; sleep 0.3; }
wait_exit() {  # the process ends by itself within 10 s, with status 0
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$pid" 2>/dev/null && fail "the window did not close"
  wait "$pid" || fail "exit status $?"
  if grep -q -i "validation" "$log"; then fail "validation messages"; fi
}
still_running() { sleep 0.8; kill -0 "$pid" 2>/dev/null || fail "the window closed"; }

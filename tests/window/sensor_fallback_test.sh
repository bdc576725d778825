#!/usr/bin/env bash
# Runs inside xvfb-run: `airclay run --hands sensor` on a machine without a hand sensor names each
# missing sensor once, turns the simulated hand on, and --record writes the frames it produced; the
# tool keys reach the hand (F4 picks the sphere selection) and the recording replays.
set -euo pipefail
airclay="$1"
dir="$(mktemp -d)"
"$airclay" run --size 640x480 --hands sensor --record "$dir/rec.jsonl" 2>"$dir/log" &
pid=$!
log="$dir/log"
source "$(dirname "$0")/wait_for_window.sh"
# The tool keys reach the hand only once the fallback has turned it on: wait for that, not a fixed
# time (under load the sensor probes took longer than the 1 s this waited, and F4 was dropped).
for _ in $(seq 200); do
  grep -q "simulated hand is on" "$log" && break
  sleep 0.1
done
sleep 0.5
for key in F4 Return F6 F1; do
  xdotool key --window "$wid" "$key"
  sleep 0.4
done
xdotool key --window "$wid" Escape
wait "$pid"
cat "$dir/log"
[ "$(grep -c 'hand sensor Ultraleap' "$dir/log")" = 1 ] || { echo "the LeapC message is not there once"; exit 1; }
[ "$(grep -c 'hand sensor OpenXR' "$dir/log")" = 1 ] || { echo "the OpenXR message is not there once"; exit 1; }
grep -q "simulated hand is on" "$dir/log" || { echo "no fallback message"; exit 1; }
if grep -q -i "validation\|OpenXR-Loader" "$dir/log"; then echo "noise on stderr"; exit 1; fi
frames="$(wc -l <"$dir/rec.jsonl")"
[ "$frames" -gt 10 ] || { echo "only $frames frames recorded"; exit 1; }
grep -q '"f4"' "$dir/rec.jsonl" || { echo "the F4 key did not reach the hand frames"; exit 1; }
"$airclay" replay "$dir/rec.jsonl" --scene "$(dirname "$0")/../../assets/default_scene.json" -o "$dir/out.json" --json \
  | grep -q '"tool":"grab"' || { echo "the recording does not replay to the last tool (F1: grab)"; exit 1; }
echo "sensor fallback ok: $frames frames recorded"

# With the scripted OpenXR runtime (tests/xr_runtime) the hands come from OpenXR until the runtime
# stops the session after 2 s; then the simulated hand takes over. The recording holds OpenXR's hand.
XR_RUNTIME_JSON="$2" AIRCLAY_FAKE_XR_END_S=2 "$airclay" run --size 640x480 --hands sensor \
  --record "$dir/xr.jsonl" --frames 400 2>"$dir/xr.log" &
pid=$!
log="$dir/xr.log"
source "$(dirname "$0")/wait_for_window.sh"
wait "$pid"
cat "$dir/xr.log"
grep -q "hands: OpenXR hand tracking" "$dir/xr.log" || { echo "OpenXR was not used"; exit 1; }
grep -q "OpenXR session ended: the simulated hand is on" "$dir/xr.log" || { echo "no fallback when the session ended"; exit 1; }
grep -q '"side":"right"' "$dir/xr.jsonl" || { echo "no OpenXR hand in the recording"; exit 1; }
echo "OpenXR hands ok: $(wc -l <"$dir/xr.jsonl") frames recorded"

# With the stand-in LeapC library the hands come from Ultraleap, which wins over OpenXR.
AIRCLAY_LEAPC="$3" XR_RUNTIME_JSON="$2" "$airclay" run --size 640x480 --hands sensor --record "$dir/leap.jsonl" \
  --frames 60 2>"$dir/leap.log"
cat "$dir/leap.log"
grep -q "hands: Ultraleap (LeapC)" "$dir/leap.log" || { echo "LeapC was not used"; exit 1; }
grep -q '"id":7' "$dir/leap.jsonl" || { echo "no LeapC hand in the recording"; exit 1; }
echo "LeapC hands ok"

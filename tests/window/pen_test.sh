#!/usr/bin/env bash
# Runs inside xvfb-run: `airclay run --pen REC` tracks a synthetic pen recording and plays it in the
# window (the panel and the log show the pen tracked, then lost when the recording ends); `--pen live`
# on a machine without the pen's cameras and sensor unit says so and runs on.
set -euo pipefail
airclay="$1"
dir="$(mktemp -d)"
"$airclay" pen-rig -o "$dir/square" --path square --depth 500 --seconds 2 >/dev/null
"$airclay" run --size 640x480 --frames 300 --pen "$dir/square" 2>"$dir/log"
cat "$dir/log"
grep -q "pen: pen tracked (4 LEDs)" "$dir/log" || { echo "the pen was not tracked"; exit 1; }
grep -q "pen: pen lost" "$dir/log" || { echo "the end of the recording did not end the stroke"; exit 1; }
if grep -q -i "validation" "$dir/log"; then echo "validation messages"; exit 1; fi
"$airclay" run --size 640x480 --frames 60 --pen live 2>"$dir/live.log"
cat "$dir/live.log"
grep -q "pen: cameras missing/missing, sensor unit missing, pen lost" "$dir/live.log" \
  || { echo "no clear status without the pen's devices"; exit 1; }
echo "pen in the window ok"

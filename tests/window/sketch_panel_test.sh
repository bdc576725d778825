#!/usr/bin/env bash
# Runs inside xvfb-run: sketching, the panels keep off the drawing area. The Sketch panel is docked
# along the left edge and the view panel is away: a loop drawn in the top right corner, where the
# Sketch panel used to sit, becomes a curve and its face; a drag that starts on the panel is the
# panel's and draws nothing.
source "$(dirname "$0")/document_helpers.sh"
echo '{"objects": [], "settings": {}}' >"$dir/empty.json"
start "$dir/empty.json"
wait_title "empty.json "
key i
wait_log "sketch: on"
eval "$(xdotool getwindowgeometry --shell "$wid")"
loop() {  # $1 $2: the centre in the window, $3: the radius (pixels)
  local cx=$((X + $1)) cy=$((Y + $2))
  xdotool mousemove $((cx + $3)) "$cy"
  xdotool mousedown 1
  for a in $(seq 0 10 360); do
    xdotool mousemove "$(awk -v a="$a" -v c="$cx" -v r="$3" 'BEGIN { printf "%d", c + r * cos(a * 3.14159265 / 180) }')" \
                      "$(awk -v a="$a" -v c="$cy" -v r="$3" 'BEGIN { printf "%d", c + r * sin(a * 3.14159265 / 180) }')"
    sleep 0.01
  done
  xdotool mouseup 1
}
loop 640 140 90
wait_log "sketch: surface updated: 4 curves, 1 faces" 30
if [ -n "${AIRCLAY_SCREENSHOTS:-}" ] && command -v import >/dev/null; then import -window root "$AIRCLAY_SCREENSHOTS/sketch_panel.png"; fi
loop 120 300 60
sleep 1.5
[ "$(grep -c "surface updated" "$log")" = 1 ] || fail "a drag that started on the panel drew a curve"
key ctrl+z
wait_log "sketch: no curves"
key i
key Escape
wait_exit
echo "sketch panel ok"

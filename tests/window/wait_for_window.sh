# Sourced by the window tests: waits up to 30 s for the airclay window of process $pid and sets $wid;
# prints $log and fails if none appears (saying whether the virtual X server still answers: once a
# second airclay of one test could not open the display at all, "GLFW could not initialise": the
# server reset as the first one left; the tests now start it with -noreset).
for _ in $(seq 300); do
  wid="$(xdotool search --name '^airclay' 2>/dev/null | head -1 || true)"
  [ -n "$wid" ] && break
  sleep 0.1
done
if [ -z "$wid" ]; then
  echo "no airclay window appeared"
  if xdotool getdisplaygeometry >/dev/null 2>&1; then echo "the X server ($DISPLAY) answers"; else echo "the X server ($DISPLAY) does not answer"; fi
  cat "$log"
  kill "$pid" 2>/dev/null || true
  exit 1
fi

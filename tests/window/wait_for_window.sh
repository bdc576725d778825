# Sourced by the window tests: waits up to 30 s for the airclay window of process $pid and sets $wid;
# prints $log and fails if none appears.
for _ in $(seq 300); do
  wid="$(xdotool search --name '^airclay' 2>/dev/null | head -1 || true)"
  [ -n "$wid" ] && break
  sleep 0.1
done
[ -n "$wid" ] || { echo "no airclay window appeared"; cat "$log"; kill "$pid"; exit 1; }

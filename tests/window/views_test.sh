#!/usr/bin/env bash
# Runs inside xvfb-run: the numpad's views, read back from the camera the scene is saved with:
# 7 looks from the top, Ctrl+1 from behind, 3 from the right, 5 switches to orthographic; Home frames
# everything looking the way the view looks; numpad . frames the selection (everything selected: as
# Home does).
source "$(dirname "$0")/document_helpers.sh"
write_two_objects "$dir/two.json"
camera() {  # the saved camera's eye minus target, and whether it is orthographic
  key ctrl+s
  wait_log_count "saved $dir/two.json" "$((++saves))"
  tr -d ' \n' <"$dir/two.json" | grep -o '"camera":{[^}]*}'
}
direction() {  # $1: the camera text; prints the unit direction from the target to the eye, rounded
  echo "$1" | sed 's/.*"eye":\[\([^]]*\)\].*"target":\[\([^]]*\)\].*/\1,\2/' |
    awk -F, '{dx=$1-$4; dy=$2-$5; dz=$3-$6; l=sqrt(dx*dx+dy*dy+dz*dz); printf "%.3f %.3f %.3f %.1f\n", dx/l+0, dy/l+0, dz/l+0, l}'
}
saves=0
start "$dir/two.json"
wait_title "two.json "
key KP_7
d="$(direction "$(camera)")"
[ "${d% *}" = "0.000 1.000 0.000" ] || fail "numpad 7 does not look from the top: $d"
key ctrl+KP_1
d="$(direction "$(camera)")"
[ "${d% *}" = "0.000 0.000 -1.000" ] || fail "Ctrl+numpad 1 does not look from behind: $d"
key KP_3
c="$(camera)"
d="$(direction "$c")"
[ "${d% *}" = "1.000 0.000 0.000" ] || fail "numpad 3 does not look from the right: $d"
echo "$c" | grep -q orthographic && fail "orthographic before numpad 5"
key KP_5
camera | grep -q '"orthographic":true' || fail "numpad 5 did not switch to orthographic"
if [ -n "${AIRCLAY_SCREENSHOTS:-}" ] && command -v import >/dev/null; then import -window root "$AIRCLAY_SCREENSHOTS/right_orthographic.png"; fi
key KP_5
camera | grep -q orthographic && fail "numpad 5 again did not switch back"
# Home keeps the direction; the selection framed comes closer than everything framed.
key Home
all="$(direction "$(camera)")"
[ "${all% *}" = "1.000 0.000 0.000" ] || fail "Home changed the view's direction: $all"
xdotool key --window "$wid" ctrl+a
sleep 0.3
key KP_Decimal
both="$(direction "$(camera)")"
[ "${both% *}" = "1.000 0.000 0.000" ] || fail "numpad . changed the view's direction: $both"
[ "${both##* }" = "${all##* }" ] || fail "everything selected, numpad . framed at ${both##* } mm, Home at ${all##* } mm"
key Escape
wait_exit
echo "views ok (framed at ${all##* } mm)"

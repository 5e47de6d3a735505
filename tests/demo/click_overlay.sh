#!/usr/bin/env bash
# Run inside an X server (xvfb-run): starts celvk-demo with the tuning overlay, and for each
# X,Y given clicks there through XTEST (as a user's mouse would), or for X,Y+DX drags from
# there DX pixels to the right, or for type:TEXT types TEXT, then presses F12; one F12
# before the first. Then Escape. The screenshots go to OUTPUT_FOLDER as the demo names
# them (celvk-screenshot-0000.png is the one before any click). Exits with the demo's code.
# Usage: click_overlay.sh CELVK_DEMO OUTPUT_FOLDER "DEMO FLAGS" X,Y|X,Y+DX|type:TEXT...
set -euo pipefail
demo=$1
folder=$2
flags=$3
shift 3
# shellcheck disable=SC2086  # the flags are words
"$demo" $flags --screenshot-dir "$folder" &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
window=$(timeout 60 xdotool search --sync --name celvk-demo | head -1)
# The title shows the status line (" M=") once frames are drawn.
timeout 60 bash -c "until xdotool getwindowname '$window' | grep -q ' M='; do sleep 0.2; done"
sleep 1
xdotool mousemove --window "$window" 700 500 key F12
sleep 1
for point in "$@"; do
  at=${point%+*}
  x=${at%,*}
  y=${at#*,}
  if [[ "$point" == type:* ]]; then
    echo "click test: type ${point#type:}"
    # Slowly: the demo takes one key change a frame (tuning_overlay.h).
    xdotool type --delay 40 "${point#type:}"
    sleep 2
  elif [[ "$point" == *+* ]]; then
    echo "click test: drag from $at by ${point#*+}"
    xdotool mousemove --window "$window" "$x" "$y" mousedown 1
    # In steps with pauses: the demo sees the button held over several frames.
    for _ in 1 2 3 4; do
      sleep 0.2
      xdotool mousemove_relative -- $((${point#*+} / 4)) 0
    done
    sleep 0.2
    xdotool mouseup 1
  else
    echo "click test: click at $at"
    xdotool mousemove --window "$window" "$x" "$y" click 1
  fi
  sleep 1
  # F12 with the pointer off the panel, where it goes to the controller.
  xdotool mousemove --window "$window" 700 500 key F12
  sleep 1
done
xdotool key Escape
status=0
wait $pid || status=$?
trap - EXIT
exit $status

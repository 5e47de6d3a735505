#!/usr/bin/env bash
# Run inside an X server (xvfb-run): starts celvk-demo, then resizes its window to 1x1, to
# 3840x2160 and back, unmaps and maps it, takes a screenshot with F12 and quits with
# Escape, both typed through XTEST as a user would. Exits with the demo's exit code.
# Usage: resize_demo.sh CELVK_DEMO OUTPUT_FOLDER
set -euo pipefail
demo=$1
folder=$2
"$demo" --size 320x240 --model builtin:knot --screenshot-dir "$folder" &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
window=$(timeout 60 xdotool search --sync --name celvk-demo | head -1)
# The window opens before the pipelines are built; the title shows the status line (" M=")
# once frames are drawn, so the fixed pauses below start from a running frame loop.
timeout 60 bash -c "until xdotool getwindowname '$window' | grep -q ' M='; do sleep 0.2; done"
step() { echo "resize test: $*"; "$@"; sleep "${pause:-1}"; }
step xdotool windowsize "$window" 1 1
pause=4 step xdotool windowsize "$window" 3840 2160
step xdotool windowsize "$window" 320 240
step xdotool windowunmap "$window"
step xdotool windowmap "$window"
pause=2 step xdotool mousemove --window "$window" 20 20 key F12
xdotool mousemove --window "$window" 20 20 key Escape
status=0
wait $pid || status=$?
trap - EXIT
exit $status

#!/usr/bin/env bash
# Run inside an X server (xvfb-run): celvk-demo watching a copy of the shader sources while
# this script edits it, as a user with an editor would. Screenshot 0 before any edit; then
# flat.frag edited to draw red, the reload awaited, screenshot 1; then a typo, the error
# awaited, the window title saved, screenshot 2 (the old pipeline must stay). Exits with
# the demo's exit code.
# Usage: reload_demo.sh CELVK_DEMO SHADER_SOURCES OUTPUT_FOLDER
set -euo pipefail
demo=$1
folder=$3
rm -rf "$folder/shaders"
cp -r "$2" "$folder/shaders"
"$demo" --size 160x120 --model builtin:sphere --pipeline flat --shader-source "$folder/shaders" \
  --screenshot-dir "$folder" >"$folder/out.log" 2>"$folder/err.log" &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
window=$(timeout 60 xdotool search --sync --name celvk-demo | head -1)
waitfor() {  # PATTERN FILE: up to 60 s
  for _ in $(seq 600); do grep -q "$1" "$2" && return 0; sleep 0.1; done
  echo "reload test: timed out waiting for '$1' in $2" >&2
  cat "$folder/out.log" "$folder/err.log" >&2
  exit 1
}
screenshot() {
  xdotool mousemove --window "$window" 20 20 key F12
  waitfor "celvk-screenshot-000$1.png" "$folder/out.log"
}
sleep 1
screenshot 0
sed -i 's|  outColor = materials.items|  outColor = vec4(1, 0, 0, 1);\n  if (false) outColor = materials.items|' \
  "$folder/shaders/flat.frag"
waitfor "shaders reloaded: flat.frag" "$folder/out.log"
screenshot 1
# Line 3 of the file becomes the typo.
sed -i '3i float typo = undeclaredThing;' "$folder/shaders/flat.frag"
waitfor "shader error" "$folder/err.log"
sleep 1  # the title shows the error from the next frame on
xdotool getwindowname "$window" >"$folder/title.txt"
screenshot 2
xdotool mousemove --window "$window" 20 20 key Escape
status=0
wait $pid || status=$?
trap - EXIT
exit $status

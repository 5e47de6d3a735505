#!/usr/bin/env bash
# Runs every libFuzzer target of a build for a bounded time on seed corpora; fails on any
# crash, leak, sanitizer report or oracle finding (fuzz_support.h), leaving the input in
# BUILD/fuzz/artifacts/. Usage: tests/fuzz/run.sh BUILD_DIR [SECONDS_PER_TARGET]
# Seeds: tests/data, scenes/, the regression files in tests/fuzz/regressions, the generated
# files in tests/fuzz/seeds (skins, morph targets, animations; seeds/generate.py), and the
# shared assets (CELVK_ASSETS_DIR from the environment, else the build's CMake cache;
# skipped with a message when absent). A .gltf whose buffers are .bin files beside it is
# seeded twice: as it is, and with those buffers embedded as data URIs (the fuzzer writes
# its input alone into a scratch folder, where no .bin is), so that the animated assets
# (Fox, BoxAnimated, AnimatedMorphCube, InterpolationTest) reach the rig code.
# Two targets run at a time (one per core).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:?usage: tests/fuzz/run.sh BUILD_DIR [SECONDS_PER_TARGET]}
seconds=${2:-30}
work="$build/fuzz"
rm -rf "$work/corpus" "$work/artifacts" "$work/logs"
mkdir -p "$work/corpus" "$work/artifacts" "$work/logs"

assets=${CELVK_ASSETS_DIR:-}
if [[ -z "$assets" && -f "$build/CMakeCache.txt" ]]; then
  assets=$(sed -n 's/^CELVK_ASSETS_DIR:PATH=//p' "$build/CMakeCache.txt")
fi
if [[ -z "$assets" || ! -d "$assets" ]]; then
  echo "celvk fuzz: no shared assets at '${assets:-(unset)}' (CELVK_ASSETS_DIR); seeding from tests/data and tests/fuzz/seeds only" >&2
  assets=""
fi

# embed_buffers GLTF OUT: writes GLTF to OUT with every buffer URI naming a .bin file beside
# it replaced by a base64 data URI; OUT is removed again when there is none or it would be
# longer than the fuzzers' -max_len (images are left as they are: a missing one only warns).
embed_buffers() {
  local gltf=$1 out=$2 dir uri embedded=0
  grep -q '\.bin"' "$gltf" || return 0
  dir=$(dirname "$gltf")
  cp "$gltf" "$out"
  while read -r uri; do
    [[ -n "$uri" && -f "$dir/$uri" ]] || continue
    base64 -w0 "$dir/$uri" >"$out.base64"
    awk -v target="\"$uri\"" -v file="$out.base64" '
      BEGIN { getline data < file; data = "\"data:application/octet-stream;base64," data "\"" }
      { while ((i = index($0, target)) > 0)
          $0 = substr($0, 1, i - 1) data substr($0, i + length(target))
        print }' "$out" >"$out.tmp" && mv "$out.tmp" "$out"
    embedded=1
  done < <(grep -o '"uri"[[:space:]]*:[[:space:]]*"[^":]*\.bin"' "$gltf" | sed 's/.*"\([^"]*\)"$/\1/')
  rm -f "$out.base64"
  if [[ $embedded -eq 0 || $(stat -c %s "$out") -gt 262144 ]]; then rm -f "$out"; fi
}

# seed TARGET PATTERN...: copies matching files of at most 256 KiB into TARGET's corpus.
seed() {
  local target=$1; shift
  mkdir -p "$work/corpus/$target"
  local roots=(tests/data scenes)
  [[ -d "tests/fuzz/regressions/$target" ]] && roots+=("tests/fuzz/regressions/$target")
  [[ -d "tests/fuzz/seeds/$target" ]] && roots+=("tests/fuzz/seeds/$target")
  [[ -n "$assets" ]] && roots+=("$assets")
  local pattern name
  for pattern in "$@"; do
    find "${roots[@]}" -type f -name "$pattern" -size -257k 2>/dev/null |
      while read -r file; do
        name="$work/corpus/$target/$(printf '%s' "$file" | md5sum | cut -c1-16)-$(basename "$file")"
        cp "$file" "$name"
        if [[ $file == *.gltf ]]; then embed_buffers "$file" "${name%.gltf}-embedded.gltf"; fi
      done || true
  done
}
seed celvk-fuzz-gltf '*.gltf'
seed celvk-fuzz-glb '*.glb'
seed celvk-fuzz-obj '*.obj'
seed celvk-fuzz-scene '*.json'

targets=(celvk-fuzz-gltf celvk-fuzz-glb celvk-fuzz-obj celvk-fuzz-scene)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/reliability/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

run() {
  local target=$1
  local exe="$build/tests/fuzz/$target"
  [[ -x "$exe" ]] || { echo "celvk fuzz: $exe is not built (configure with the asan preset)" >&2; return 1; }
  # -timeout: one input taking 10 s is a finding; -rss_limit_mb: so is 2 GiB of memory.
  "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=262144 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/$target-" \
    "$work/corpus/$target" >"$work/logs/$target.log" 2>&1
}

report() {
  local target=$1 result=$2
  if [[ $result -ne 0 ]]; then
    echo "celvk fuzz: $target FAILED; last lines of $work/logs/$target.log:" >&2
    tail -n 40 "$work/logs/$target.log" >&2
    status=1
  fi
  local runs corpus
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/logs/$target.log" | tail -1)
  corpus=$(find "$work/corpus/$target" -type f | wc -l)
  echo "celvk fuzz: $target: ${runs:-?} inputs in ${seconds} s, corpus now $corpus files"
}

# Two at a time, one per core.
status=0
for (( i = 0; i < ${#targets[@]}; i += 2 )); do
  first=${targets[i]} second=${targets[i + 1]}
  run "$first" & pid1=$!
  run "$second" & pid2=$!
  result=0; wait $pid1 || result=$?; report "$first" $result
  result=0; wait $pid2 || result=$?; report "$second" $result
done
if ls "$work/artifacts/"* >/dev/null 2>&1; then
  echo "celvk fuzz: findings in $work/artifacts:" >&2
  ls -l "$work/artifacts" >&2
  status=1
fi
exit $status

#!/usr/bin/env bash
# Instructions lavapipe executes per pixel of a render, counted by cachegrind
# (README, "Performance", issue 12's seventh round). Wall time on a shared
# machine swings by tens of percent; this count repeats to under 1 %, so it can
# judge a shader change of a few percent. lavapipe runs the shader in the
# calling thread (LP_NUM_THREADS=0); the 128x128 render's total is taken from
# the 256x256 one's, so start-up, scene building and the shader compile cancel
# out; each size runs twice and the second run counts (valgrind's CPU is not
# the host's, so the first run under it compiles the shader into Mesa's cache).
#
#   scripts/lavapipe_instructions.sh [BUILD_DIR] [RENDER ARGUMENTS...]
#   scripts/lavapipe_instructions.sh build --aov depth    # a depth pixel
# Default arguments: scenes/meshes/bunny_1k_quad.obj --level 8. Needs valgrind.
set -euo pipefail
cd "$(dirname "$0")/.."

build=${1:-build}
shift || true
args=("$@")
[[ ${#args[@]} -gt 0 ]] || args=(scenes/meshes/bunny_1k_quad.obj --level 8)
ext=png
for a in "${args[@]}"; do [[ $a == --aov ]] && ext=pfm; done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Total instructions of one render of size x size.
count() {
  LP_NUM_THREADS=0 valgrind --tool=cachegrind --cache-sim=no \
    --cachegrind-out-file="$work/cg.out" "$build/smoothrt" render "${args[@]}" \
    --width "$1" --height "$1" --backend vulkan -o "$work/image.$ext" > /dev/null 2>&1
  cg_annotate "$work/cg.out" | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }'
}

count 128 > /dev/null
small=$(count 128)
count 256 > /dev/null
large=$(count 256)
# 256^2 - 128^2 = 49,152 pixels
echo "$(( (large - small) / 49152 )) instructions per pixel (${args[*]})"

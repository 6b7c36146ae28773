#!/usr/bin/env bash
# The checks to run once on a machine with a real GPU (see the README,
# "Backends"): the devices, the test suite, the conformance suite, bench at
# three sizes on every backend, and one 1920x1080 frame. Writes
# $OUT_DIR/gpu_check.json (every figure) and $OUT_DIR/gpu_check.txt (the
# same as text tables). Expects a built tree (build/ by default).
#
#   scripts/gpu_check.sh [BUILD_DIR] [OUT_DIR]
#   SMOOTHRT_GPU_CHECK_QUICK=1 scripts/gpu_check.sh   # skip ctest (a rehearsal)
set -uo pipefail
cd "$(dirname "$0")/.."

build=${1:-build}
out=${2:-${OUT:-gpu-check}}
bin="$build/smoothrt"
mkdir -p "$out"
text="$out/gpu_check.txt"
: > "$text"
status=0

section() { printf '\n== %s\n' "$1" | tee -a "$text"; }
# Runs a command, appending its output to the text report; records failure.
run() {
  "$@" 2>&1 | tee -a "$text"
  local rc=${PIPESTATUS[0]}
  [ "$rc" -eq 0 ] || { echo "FAILED ($rc): $*" | tee -a "$text"; status=1; }
  return 0
}

section "machine"
run uname -a
command -v nvidia-smi > /dev/null && run nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv
section "smoothrt devices"
run "$bin" devices

if [ "${SMOOTHRT_GPU_CHECK_QUICK:-0}" != 1 ]; then
  section "ctest"
  run ctest --test-dir "$build" --output-on-failure -j4
fi

section "conformance suite"
run "$bin" conform scenes/conformance/*.json --out-dir "$out/conform"

section "bench: bunny_1k_quad at levels 8, 16 and 32, 1024x1024, every backend"
for level in 8 16 32; do
  run "$bin" bench scenes/meshes/bunny_1k_quad.obj --level "$level" --width 1024 --height 1024 \
    --backend all --repeat 3 --json "$out/bench_level$level.json"
done

section "a 1920x1080 frame of scenes/bunny.json, every backend"
run "$bin" bench scenes/bunny.json --width 1920 --height 1080 --backend all --repeat 3 \
  --json "$out/bench_1080p.json"

# One JSON holding every bench report, keyed by file name.
python3 - "$out" <<'PY' || status=1
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
report = {p.stem: json.loads(p.read_text()) for p in sorted(out.glob("bench_*.json"))}
report["text_report"] = "gpu_check.txt"
(out / "gpu_check.json").write_text(json.dumps(report, indent=2) + "\n")
PY
echo "gpu_check: $( [ $status -eq 0 ] && echo passed || echo 'FAILED (see above)'), reports in $out/" | tee -a "$text"
exit $status

#!/usr/bin/env bash
# One smoothrt render split over a Slurm job array (README "Splitting a
# render across machines"): each array task renders one band of rows
# (`render --tile K/N`) or one frame of a turntable (`--frames N --frame K`),
# K = SLURM_ARRAY_TASK_ID; a dependent job then stitches the bands.
#
#   sbatch --array=0-7 slurm_render.sbatch tile  8 PARTS_DIR OUT.png -- INPUT [render options]
#   sbatch --dependency=afterok:JOBID slurm_render.sbatch stitch 8 PARTS_DIR OUT.png
#   sbatch --array=0-359 slurm_render.sbatch frame 360 frame%04d.png -- INPUT [render options]
#
# slurm_submit.sh makes both submissions of a tiled render. PARTS_DIR and the
# outputs must be on a file system every node sees. SMOOTHRT names the
# program (default: smoothrt on PATH).
#SBATCH --job-name=smoothrt
#SBATCH --ntasks=1
#SBATCH --output=smoothrt-%A_%a.log
set -euo pipefail

smoothrt=${SMOOTHRT:-smoothrt}
mode=${1:?usage: slurm_render.sbatch tile|frame|stitch N ...}
count=${2:?the number of tiles or frames}
shift 2

task_index() {
  if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
    echo "slurm_render: '$mode' runs as an array task (sbatch --array=0-$((count - 1)))" >&2
    exit 2
  fi
  echo "$SLURM_ARRAY_TASK_ID"
}

# A part's name: tile_K.EXT in PARTS_DIR, EXT that of the whole image.
part_name() { echo "$1/tile_$3.${2##*.}"; }

case "$mode" in
  tile)
    parts=$1 out=$2
    [ "${3:-}" = "--" ] || { echo "slurm_render: expected -- before the render arguments" >&2; exit 2; }
    shift 3
    k=$(task_index)
    mkdir -p "$parts"
    exec "$smoothrt" render "$@" --quiet --tile "$k/$count" -o "$(part_name "$parts" "$out" "$k")"
    ;;
  frame)
    pattern=$1
    [ "${2:-}" = "--" ] || { echo "slurm_render: expected -- before the render arguments" >&2; exit 2; }
    shift 2
    k=$(task_index)
    exec "$smoothrt" render "$@" --quiet --frames "$count" --frame "$k" -o "$pattern"
    ;;
  stitch)
    parts=$1 out=$2
    files=()
    for ((k = 0; k < count; ++k)); do files+=("$(part_name "$parts" "$out" "$k")"); done
    exec "$smoothrt" stitch "${files[@]}" -o "$out"
    ;;
  *)
    echo "slurm_render: unknown mode '$mode' (tile, frame or stitch)" >&2
    exit 2
    ;;
esac

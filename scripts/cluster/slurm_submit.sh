#!/usr/bin/env bash
# Submits a tiled render to Slurm: an array of N render tasks, then a stitch
# job that runs once every task has succeeded (afterok). Prints both job ids.
#
#   slurm_submit.sh N PARTS_DIR OUT.png -- INPUT [render options] [-- sbatch options]
#
# Extra sbatch options (partition, account, time) come from SBATCH_* variables
# or ~/.slurm defaults as usual; SMOOTHRT names the program on the nodes.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
count=${1:?usage: slurm_submit.sh N PARTS_DIR OUT -- INPUT [render options]}
parts=${2:?the folder for the parts (shared by every node)}
out=${3:?the whole image}
[ "${4:-}" = "--" ] || { echo "slurm_submit: expected -- before the render arguments" >&2; exit 2; }
shift 4

array=$(sbatch --parsable --array=0-$((count - 1)) "$here/slurm_render.sbatch" \
  tile "$count" "$parts" "$out" -- "$@")
array=${array%%;*}  # --parsable prints "id" or "id;cluster"
stitch=$(sbatch --parsable --dependency=afterok:"$array" --kill-on-invalid-dep=yes \
  "$here/slurm_render.sbatch" stitch "$count" "$parts" "$out")
echo "render array: $array  stitch: ${stitch%%;*}"

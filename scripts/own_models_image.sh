#!/usr/bin/env bash
# Renders docs/images/own_models.png, the picture of README's "Using your own
# models", from binary PLY files made by a real tool (`assimp export`, Debian
# assimp-utils) out of two meshes of scenes/meshes/:
#  - OpenSubdiv's pawn, a Z-up model: as it arrives (no --up, lying on its
#    side), then with --up z;
#  - the 1002-quad bunny: a three-frame turntable (--frames 3).
#
#   scripts/own_models_image.sh [path/to/smoothrt]     default: build/smoothrt
#
# Needs `assimp` and ImageMagick's `convert` (scripts/setup.sh installs both).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
smoothrt=${1:-$root/build/smoothrt}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

assimp export "$root/scenes/meshes/catmark_pawn.obj" "$work/pawn.ply" -fplyb > /dev/null
assimp export "$root/scenes/meshes/bunny_1k_quad.obj" "$work/bunny.ply" -fplyb > /dev/null
common=(--backend cpu --width 256 --height 256 --spp 4 --quiet)
"$smoothrt" render "$work/pawn.ply" -o "$work/pawn_as_is.png" "${common[@]}"
"$smoothrt" render "$work/pawn.ply" --up z -o "$work/pawn_up_z.png" "${common[@]}"
"$smoothrt" render "$work/bunny.ply" --frames 3 -o "$work/bunny%d.png" "${common[@]}" \
  --stats "$work/stats.json"
convert "$work/pawn_as_is.png" "$work/pawn_up_z.png" "$work/bunny0.png" "$work/bunny1.png" \
  "$work/bunny2.png" +append "$root/docs/images/own_models.png"
echo "own_models_image: wrote docs/images/own_models.png"

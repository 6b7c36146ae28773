#!/usr/bin/env bash
# Renders the demo scenes into docs/images/ as side-by-side pairs (coarse |
# smooth), every pixel made by smoothrt itself, and writes docs/gallery.md:
# one line per image with the backend, render time and triangle count of
# each half (from --stats).
#
#   scripts/gallery.sh [path/to/smoothrt]        default: build/smoothrt
#
# Environment: BACKEND (default cpu), WIDTH (480), HEIGHT (360), SPP (4),
# THREADS (default: all cores), BEFORE_SMOOTHRT (a smoothrt built before the
# self-shadow fix, e.g. from 82f1917: adds the blotches before/after pair). Needs ImageMagick's `convert`; installs the
# Debian package `imagemagick` when it is missing.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
smoothrt=${1:-$root/build/smoothrt}
backend=${BACKEND:-cpu}
width=${WIDTH:-480}
height=${HEIGHT:-360}
spp=${SPP:-4}
images=$root/docs/images
gallery=$root/docs/gallery.md

if [ ! -x "$smoothrt" ]; then
  echo "gallery: no smoothrt at $smoothrt; build it first or pass its path" >&2
  exit 2
fi

# ImageMagick puts the halves side by side.
if command -v dpkg-query >/dev/null &&
   ! dpkg-query -W -f='${Status}' imagemagick 2>/dev/null | grep -q "install ok installed"; then
  as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  echo "gallery: installing imagemagick"
  export DEBIAN_FRONTEND=noninteractive
  "${as_root[@]}" apt-get update -qq
  "${as_root[@]}" apt-get install -y -qq --no-install-recommends imagemagick
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$images"

threads=()
[ -z "${THREADS:-}" ] || threads=(--threads "$THREADS")

# render NAME SCENE [smoothrt options...]: one half, with its stats.
render() {
  local name=$1 scene=$2
  shift 2
  "$smoothrt" render "$root/scenes/$scene" -o "$work/$name.png" --stats "$work/$name.json" \
    --backend "$backend" --width "$width" --height "$height" --spp "$spp" --quiet \
    "${threads[@]}" "$@"
}

# stat_of NAME KEY: one value of a --stats file (strings without their quotes).
stat_of() {
  sed -n "s/^ *\"$2\": \"\{0,1\}\([^\"]*\)\"\{0,1\},\{0,1\}$/\1/p" "$work/$1.json"
}

# summary NAME: "cpu, 0.38 s, 24,576 triangles"
summary() {
  awk -v backend="$(stat_of "$1" backend)" -v ms="$(stat_of "$1" total_ms)" \
      -v tris="$(stat_of "$1" triangles)" '
    function group(n,  s, out) {
      s = sprintf("%d", n)
      out = ""
      while (length(s) > 3) {
        out = "," substr(s, length(s) - 2) out
        s = substr(s, 1, length(s) - 3)
      }
      return s out
    }
    BEGIN { printf "%s, %.2f s, %s triangles", backend, ms / 1000, group(tris) }'
}

{
  echo "<!-- Written by scripts/gallery.sh; rerun it rather than editing by hand. -->"
  echo "Every image below is two renders by \`smoothrt render --backend $backend\` at"
  echo "${width}×${height}, $spp spp, put side by side: the coarse input on the left, the"
  echo "smoothed surface on the right. Times are each render's \`total_ms\` from \`--stats\`"
  echo "(load, smooth, tessellate, BVH, trace, overlay and PNG), on $(nproc) cores."
  echo
} > "$work/gallery.md"

# pair NAME "caption" LEFT-SCENE [options...] -- RIGHT-SCENE [options...]
pair() {
  local name=$1 caption=$2
  shift 2
  local left=()
  while [ "$1" != "--" ]; do
    left+=("$1")
    shift
  done
  shift
  render "$name.left" "${left[@]}"
  render "$name.right" "$@"
  convert "$work/$name.left.png" "$work/$name.right.png" +append -strip \
    -define png:compression-level=9 "$images/$name.png"
  {
    echo "![$name](images/$name.png)"
    echo "$caption Left: $(summary "$name.left"); right: $(summary "$name.right")."
    echo
  } >> "$work/gallery.md"
  echo "gallery: docs/images/$name.png"
}

pair cube "**Cube → sphere** (the paper's test): the 6-quad cube with its edges, and its \
six bicubic Bézier patches with their control nets in orange, hidden lines hidden." \
  cube_flat.json --overlay edges -- cube_sphere.json --overlay control

pair bunny_quads "**Quads → bicubic Bézier, the hard case**: the 1002-quad bunny (334 \
triangles split into three quads each, so every vertex is irregular), flat, and smoothed at \
level 8 — the silhouette loses its facets, but the quad rule wrinkles at the irregular \
vertices, and the shading hides it only in part." \
  paper_quad_flat.json -- paper_quad_smooth.json

pair bunny_tris "**Triangles → Curved PN triangles**: the 1000-triangle bunny, flat, and \
smoothed at level 8." \
  paper_tri_flat.json -- paper_tri_smooth.json

pair hybrid "**Mixed quads and triangles**: the 347-quad + 306-triangle bunny with its \
input edges, and smoothed — quads and triangles share each edge's curve, so no cracks." \
  hybrid.json --smoothing flat --overlay edges -- hybrid.json

pair pyramid "**A quad meets four triangles**: the pyramid's edges, flat and on the \
smooth surface, where the triangles' PN patches follow the quad's boundary curves." \
  pyramid.json --smoothing flat --overlay edges -- pyramid.json --overlay edges

pair pawn "**Smooth reflections**: a chrome pawn (two mirror bounces) reflecting the \
checker floor, faceted on the flat input and continuous on the smooth surface." \
  pawn_mirror_flat.json -- pawn_mirror_smooth.json

pair sharp_edges "**Sharp edges**: every edge smooth (left), and with \`crease_angle\` 40 on the \
cube and the capped cylinder and the pawn's own OpenSubdiv crease tags (right): the cube stays \
a cube, the cylinder's rim a circle with a smooth side, the pawn's base rings sharp." \
  sharp_edges_smooth.json -- sharp_edges.json

pair normals "**\`--normals geometric\`**: the smoothed cube shaded with the paper's \
interpolated normals (left) and with each patch's true normal (right), which shows the seams \
where neighbouring patches meet at up to 6.3° (METHOD.md)." \
  cube_sphere.json -- cube_sphere.json --normals geometric

# Before/after of the self-shadow fix (issue 14): the same scene by a binary
# from before it (left) and this one (right).
if [ -n "${BEFORE_SMOOTHRT:-}" ]; then
  after=$smoothrt
  smoothrt=$BEFORE_SMOOTHRT render blotches.left blotch_side.json
  smoothrt=$after render blotches.right blotch_side.json
  convert "$work/blotches.left.png" "$work/blotches.right.png" +append -strip \
    -define png:compression-level=9 "$images/blotches.png"
  {
    echo "![blotches](images/blotches.png)"
    echo "**Self-shadow blotches, before and after the fix**: the 1k-quad bunny lit from the \
side, by smoothrt before the shadow-ray skip (left: dark blotches where shadow rays hit the \
surface's own wrinkles) and with it (right: most are gone; the measure of \
tests/self_shadow_test.cpp, pixels facing the light with n·l > 0.3, is 0 on this model lit from \
the front and from the side; spots remain where the light grazes). Left: $(summary blotches.left); right: $(summary blotches.right)."
    echo
  } >> "$work/gallery.md"
  echo "gallery: docs/images/blotches.png"
fi

mv "$work/gallery.md" "$gallery"
echo "gallery: docs/gallery.md ($(du -ch "$images"/*.png | tail -1 | cut -f1) of images)"

#!/usr/bin/env bash
# Installs the build with `cmake --install` into a scratch prefix and uses it
# from outside, as a user would (README "Use it as a library"):
#   - tests/consumer, a CMake project: find_package(smoothrt 0.2), linked
#     against the shared and then the static library, its checks run;
#   - the README's C++ example (examples/smooth_cube.cpp) built with
#     pkg-config alone, and run;
#   - the installed program: --version and a render;
#   - the README's Python example against the installed module (not in the
#     sanitizer build, which has no module: skipped there, said why).
# Usage: consumer_test.sh BUILD_DIR SOURCE_DIR PYTHON [SANITIZER_FLAGS]
set -euo pipefail
build=$1 source=$2 python=$3 sanitize=${4:-}
work=$build/install-test
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
echo "installed into $prefix"

for kind in shared static; do
  static=OFF; [ $kind = static ] && static=ON
  cmake -S "$source/tests/consumer" -B "$work/consumer-$kind" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCONSUMER_STATIC=$static -DSMOOTHRT_EXAMPLES="$source/examples" \
    -DCMAKE_CXX_FLAGS="$sanitize" -DCMAKE_EXE_LINKER_FLAGS="$sanitize" > "$work/configure-$kind.log"
  cmake --build "$work/consumer-$kind" -j2 > "$work/build-$kind.log" || { cat "$work/build-$kind.log"; exit 1; }
  (cd "$work/consumer-$kind" && ./consumer_check && ./smooth_cube | tee smooth_cube.out)
  grep -qx "768 triangles, 386 vertices" "$work/consumer-$kind/smooth_cube.out"
  [ -s "$work/consumer-$kind/cube.png" ]
  echo "consumer ($kind library): ok"
done

# pkg-config, no CMake: the README example from its one command line.
pc=$(find "$prefix" -name smoothrt.pc)
[ -n "$pc" ] || { echo "no smoothrt.pc installed"; exit 1; }
export PKG_CONFIG_PATH=${pc%/*}
# shellcheck disable=SC2046
g++ -std=c++20 $sanitize "$source/examples/smooth_cube.cpp" -o "$work/smooth_cube_pc" \
  $(pkg-config --cflags --libs smoothrt)
libdir=$(pkg-config --variable=libdir smoothrt)
(cd "$work" && LD_LIBRARY_PATH=$libdir ./smooth_cube_pc | grep -qx "768 triangles, 386 vertices")
echo "pkg-config build: ok"

# The shared library exports the API and nothing else (cmake/libsmoothrt.map).
others=$(nm -DC --defined-only "$libdir/libsmoothrt.so" | grep -v " smoothrt::\| for smoothrt::" || true)
[ -z "$others" ] || { echo "libsmoothrt.so exports more than the API:"; echo "$others"; exit 1; }
echo "dynamic symbols: $(nm -D --defined-only "$libdir/libsmoothrt.so" | wc -l), all the API's"
# The archive: the code compiled into it from elsewhere (volk, stb) was made
# local when it was built, so every strong global it defines is smoothrt's
# (the weak ones are template and inline instances any program may hold).
others=$(nm -gC --defined-only "$libdir/libsmoothrt.a" | awk 'NF >= 3 && $2 ~ /^[TDBR]$/' \
  | grep -v " smoothrt::\| for smoothrt::" || true)
[ -z "$others" ] || { echo "libsmoothrt.a defines globals beyond the API:"; echo "$others" | head; exit 1; }

"$prefix/bin/smoothrt" --version | grep -qx "smoothrt $(pkg-config --modversion smoothrt)"
"$prefix/bin/smoothrt" render "$source/scenes/meshes/catmark_cube.obj" --backend cpu --width 64 --height 48 \
  -o "$work/installed.png" --quiet
[ -s "$work/installed.png" ]
[ -s "$prefix/share/man/man1/smoothrt.1.gz" ]
# The completion, asked as bash asks it: subcommands, then an option's choices.
complete_words() {
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _smoothrt; echo "${COMPREPLY[*]}"' \
    _ "$prefix/share/bash-completion/completions/smoothrt" "$@"
}
[ "$(complete_words smoothrt te)" = "tessellate" ]
[ "$(complete_words smoothrt render --aov "")" = "color depth normal primid objid all" ]
[ "$(complete_words smoothrt render --back)" = "--backend" ]
echo "installed program, man page and completion: ok"

if [ -n "$sanitize" ]; then
  echo "the Python example: skipped, the sanitizer build has no Python module"
  exit 0
fi
module=$(find "$prefix" -name 'smoothrt*.so' -path '*dist-packages*')
[ -n "$module" ] || { echo "no Python module installed"; exit 1; }
mkdir -p "$work/python"  # its own folder: the C++ examples wrote a cube.png too
(cd "$work/python" && PYTHONPATH=$(dirname "$module") "$python" "$source/examples/smooth_and_render.py" | tee python.out)
grep -q "^768 triangles; face of each: \[128 128 128 128 128 128\]" "$work/python/python.out"
"$python" -c "from PIL import Image; im = Image.open('$work/python/cube.png'); assert im.size == (320, 240), im.size"
echo "Python example against the installed module: ok"

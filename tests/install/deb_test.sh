#!/usr/bin/env bash
# The Debian package: `cpack -G DEB` from the build, then what is in it and
# what it asks for (dpkg-deb), whether apt could install it here (a dry run:
# every dependency resolvable), what lintian finds (where it is installed),
# and that the program and the Python module run from the package's own
# files. .ci/run then installs it for real with apt-get (README "Install").
# Usage: deb_test.sh BUILD_DIR SOURCE_DIR PYTHON
set -euo pipefail
build=$1 source=$2 python=$3
work=$build/deb-test
rm -rf "$work" && mkdir -p "$work"
(cd "$build" && cpack -G DEB -B "$work" > "$work/cpack.log") || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/smoothrt_*.deb)
echo "built $(basename "$deb")"

dpkg-deb --info "$deb" > "$work/info.txt"
grep -q "^ Package: smoothrt$" "$work/info.txt"
grep -q "^ Version: $(sed -n 's/^project(smoothrt VERSION \([0-9.]*\).*/\1/p' "$source/CMakeLists.txt")$" "$work/info.txt"
depends=$(sed -n 's/^ Depends: //p' "$work/info.txt")
echo "depends: $depends"
for wanted in libassimp5 libopenexr-3-1-30 libvulkan1 libstdc++6 python3-numpy; do
  case ", $depends," in *", $wanted"[\ ,]*) ;; *) echo "missing dependency $wanted"; exit 1 ;; esac
done

# The path of each entry (a symlink's own, not its target's).
dpkg-deb --contents "$deb" | sed 's/ -> .*//' | awk '{print $6}' > "$work/contents.txt"
for path in ./usr/bin/smoothrt ./usr/lib/libsmoothrt.so.0.2 ./usr/lib/libsmoothrt.so.0.2.0 \
            ./usr/lib/libsmoothrt.so ./usr/lib/libsmoothrt.a \
            ./usr/include/smoothrt/smoothrt.h ./usr/include/smoothrt/version.h \
            ./usr/lib/cmake/smoothrt/smoothrtConfig.cmake ./usr/lib/pkgconfig/smoothrt.pc \
            ./usr/share/man/man1/smoothrt.1.gz ./usr/share/bash-completion/completions/smoothrt \
            ./usr/share/doc/smoothrt/copyright; do
  grep -qx "$path" "$work/contents.txt" || { echo "not in the package: $path"; exit 1; }
done
grep -q "^./usr/lib/python3/dist-packages/smoothrt\..*\.so$" "$work/contents.txt"
# Nothing of the internals: no header but the public ones.
if grep "^./usr/include/" "$work/contents.txt" | grep -v "^./usr/include/smoothrt/" | grep -q "\.h$"; then
  echo "headers outside include/smoothrt"; exit 1
fi
echo "contents: ok"

if [ "$(id -u)" -eq 0 ]; then
  apt-get install -s -qq "$deb" > "$work/apt-simulate.log" 2>&1 || { cat "$work/apt-simulate.log"; exit 1; }
  grep -q "^Inst smoothrt" "$work/apt-simulate.log"
  echo "apt-get install (dry run): every dependency resolves"
fi

if command -v lintian > /dev/null; then
  # Errors fail the test, all but one: a package built by CPack from the
  # source tree, not from a Debian source package, has no Debian changelog
  # (the project's history is its git log). Warnings are kept in the log.
  lintian --tag-display-limit 0 --suppress-tags no-changelog \
    "$deb" > "$work/lintian.txt" 2>&1 || true
  if grep -q "^E: " "$work/lintian.txt"; then
    grep "^E: " "$work/lintian.txt"; exit 1
  fi
  echo "lintian: no errors ($(grep -c '^W: ' "$work/lintian.txt" || true) warnings, in $work/lintian.txt)"
fi

root=$work/root
dpkg-deb -x "$deb" "$root"
LD_LIBRARY_PATH=$root/usr/lib "$root/usr/bin/smoothrt" render --backend cpu --width 48 --height 32 \
  -o "$work/from-package.png" --quiet
[ -s "$work/from-package.png" ]
(cd "$work" && LD_LIBRARY_PATH=$root/usr/lib PYTHONPATH=$root/usr/lib/python3/dist-packages \
  "$python" -c "import smoothrt; assert smoothrt.__version__ == '$(sed -n 's/^project(smoothrt VERSION \([0-9.]*\).*/\1/p' "$source/CMakeLists.txt")'")
echo "the packaged program and module run: ok"

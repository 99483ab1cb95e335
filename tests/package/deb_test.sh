#!/usr/bin/env bash
# The two Debian packages of a build tree (docs/library.md, "Debian package"): checks their
# metadata (the runtime Depends from dpkg-shlibdeps, the -dev's Depends on the same version, the
# shlibs file), which files each holds and where, then unpacks both with dpkg -x into a scratch root
# and runs that tree: its programs, libraries and Python module resolve every glassbench library
# from the root, `glassbench --version`, a reference and raster of the shipped default scene and a
# compare whose heatmaps load the packaged image module, and the consumer project built against the
# unpacked runtime + dev packages (tests/package/common.sh).
#
# dpkg -x rather than dpkg -i: no root needed, and the machine's /usr is left alone, so the test
# runs the same as root in CI and as a developer. No LD_LIBRARY_PATH either, even though the root
# is not /: every packaged program and library finds the others through a run-time path relative
# to its own place ($ORIGIN), so the unpacked tree works where it lies (and LD_LIBRARY_PATH is
# removed for every check, so that one set outside cannot hide a missing path).
# Usage: deb_test.sh BUILD_DIR [DEB_DIR]: the packages in DEB_DIR (as `make package` leaves them),
# or, without DEB_DIR, made from BUILD_DIR with CPack into a scratch directory first.
set -euo pipefail
build=$(realpath "$1")
src=$(realpath "$(dirname "$0")/../..")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$src/tests/package/common.sh"
load_layout "$build"
if [ $# -ge 2 ]; then
  debs=$(realpath "$2")
else
  debs=$work/cpack
  cpack -G DEB -B "$debs" --config "$build/CPackConfig.cmake" > "$work/cpack.log" 2>&1 \
    || { cat "$work/cpack.log"; fail "cpack"; }
fi
arch=$(dpkg --print-architecture)
runtime=$debs/glassbench_${version}_$arch.deb
dev=$debs/glassbench-dev_${version}_$arch.deb
[ -f "$runtime" ] && [ -f "$dev" ] || fail "no $runtime and $dev: $(ls "$debs")"

# Metadata. The runtime Depends are dpkg-shlibdeps's: the libraries the ELF files load, never
# glassbench itself (its own libraries are in it).
depends=$(dpkg-deb -f "$runtime" Depends)
for lib in libembree3 libopenimageio libosmesa6 libtbb libassimp libopenexr libc6; do
  [[ "$depends" == *"$lib"* ]] || fail "runtime Depends lacks $lib: $depends"
done
[[ "$depends" != *glassbench* ]] || fail "runtime depends on itself: $depends"
dev_depends=$(dpkg-deb -f "$dev" Depends)
for dep in "glassbench (= $(dpkg-deb -f "$runtime" Version))" nlohmann-json3-dev libglm-dev; do
  [[ "$dev_depends" == *"$dep"* ]] || fail "glassbench-dev Depends lacks '$dep': $dev_depends"
done
dpkg-deb -I "$runtime" shlibs | grep -q "^libglassbench_core $soversion glassbench (>= $version)" \
  || fail "runtime shlibs: $(dpkg-deb -I "$runtime" shlibs)"

# Contents: the runtime package holds what runs, the -dev what builds against it, nothing twice.
root=$work/root
dpkg -x "$runtime" "$root"
dpkg -x "$dev" "$work/dev_only"
dpkg -x "$dev" "$root"
check_installed_libraries "$root/usr"
for f in usr/share/glassbench/scenes/default.json usr/share/glassbench/env/courtyard.exr \
         usr/share/doc/glassbench/library.md usr/share/doc/glassbench/README.md; do
  [ -e "$root/$f" ] || fail "missing /$f"
done
! dpkg-deb -c "$runtime" | grep -Eq '/usr/include/|/cmake/|/pkgconfig/|libglassbench_[a-z]+\.so( |$)' \
  || fail "development files in the runtime package"
for f in usr/include/glassbench/compare/comparison.h "usr/$libdir/cmake/glassbench/glassbench-config.cmake" \
         "usr/$libdir/pkgconfig/glassbench.pc"; do
  [ -f "$work/dev_only/$f" ] || fail "glassbench-dev lacks /$f"
done
for m in $libraries; do
  [ "$(readlink "$work/dev_only/usr/$libdir/libglassbench_$m.so")" = "libglassbench_$m.so.$soversion" ] \
    || fail "glassbench-dev lacks the development link libglassbench_$m.so"
done
[ -z "$(find "$work/dev_only" -type f -exec sh -c 'head -c4 "$1" | grep -q ELF && echo "$1"' _ {} \;)" ] \
  || fail "glassbench-dev holds ELF files"

# The unpacked tree runs: the shipped default scene at 32 x 32, then the consumer and Python checks.
bin=$root/usr/bin/glassbench
(
  cd "$work"
  unset LD_LIBRARY_PATH
  "$bin" --version | grep -q "^glassbench" || fail "--version"
  "$bin" reference --scene "$root/usr/share/glassbench/scenes/default.json" --size 32 --spp 1 -o ref.exr > /dev/null
  "$bin" raster --scene "$root/usr/share/glassbench/scenes/default.json" --size 32 -o raster.exr > /dev/null
  "$bin" compare ref.exr raster.exr -o maps > /dev/null
  ls maps/*.png > /dev/null || fail "no heatmap"
) || exit 1
check_consumer "$root/usr"
check_python "$root/usr"
echo "deb_test: ok ($(du -h "$runtime" | cut -f1) + $(du -h "$dev" | cut -f1), Depends: $depends)"

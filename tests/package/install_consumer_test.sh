#!/usr/bin/env bash
# Installs the build tree into a scratch prefix and checks it as a user's project sees it
# (docs/library.md): shared libraries with SONAMEs under lib/<multiarch>, run-time paths relative to
# the tree that resolve every glassbench library inside it, assets and docs where Debian puts them,
# then a consumer project built with find_package(glassbench) and with pkg-config, run against the
# installed CLI (tests/package/common.sh), and the installed Python module.
# Usage: install_consumer_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1")
src=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$src/tests/package/common.sh"
load_layout "$build"
prefix=$work/prefix

cmake --install "$build" --prefix "$prefix" > "$work/install.log"
check_installed_libraries "$prefix"
for f in "$prefix"/bin/glassbench "$prefix"/bin/glassbench-full "$prefix/$libdir"/libglassbench_*.so.*; do
  ! readelf -d "$f" | grep -q "$build" || fail "$f: a run-time path names the build tree"
done
[ -f "$prefix/include/glassbench/compare/comparison.h" ] || fail "headers not in include/glassbench"
[ -f "$prefix/$libdir/cmake/glassbench/glassbench-config.cmake" ] || fail "CMake package not in $libdir/cmake"
[ -f "$prefix/share/glassbench/env/courtyard.exr" ] || fail "assets not in share/glassbench"
[ -f "$prefix/share/doc/glassbench/library.md" ] || fail "docs not in share/doc/glassbench"
check_consumer "$prefix"
check_python "$prefix"
echo "install_consumer_test: ok"

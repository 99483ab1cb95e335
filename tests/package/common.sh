# Shared by install_consumer_test.sh and deb_test.sh: checks of an installed (or unpacked) glassbench
# tree under PREFIX, and a user's project built and run against it. Sourced; needs $work (a scratch
# directory), $src (the source tree) and BUILD_DIR/tests/package/layout.env loaded (load_layout).
fail() { echo "${0##*/}: $*" >&2; exit 1; }

load_layout() {
  local env=$1/tests/package/layout.env
  [ -f "$env" ] || fail "$env missing: configure the build tree first"
  # shellcheck source=/dev/null
  . "$env"
}

# FILE is a shared library whose SONAME is SONAME.
check_soname() {
  readelf -h "$1" | grep -q 'Type:[[:space:]]*DYN' || fail "$1 is not a shared object"
  local soname
  soname=$(readelf -d "$1" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
  [ "$soname" = "$2" ] || fail "$1: SONAME '$soname', expected '$2'"
}

# FILE's run-time path is exactly RUNPATH (readelf prints the ':'-joined list).
check_runpath() {
  local runpath
  runpath=$(readelf -d "$1" | sed -n 's/.*(RUNPATH).*\[\(.*\)\]/\1/p')
  [ "$runpath" = "$2" ] || fail "$1: RUNPATH '$runpath', expected '$2'"
}

# The dynamic loader resolves every libglassbench_* that FILE needs to LIBDIR and nothing is
# missing, with no LD_LIBRARY_PATH: the tree must find its own libraries through its run-time paths.
check_resolves() {
  local file=$1 dir out
  dir=$(realpath "$2")
  out=$(env -u LD_LIBRARY_PATH ldd "$file") || fail "ldd $file"
  ! grep -q 'not found' <<< "$out" || fail "$file: $(grep 'not found' <<< "$out" | tr -s ' \t' ' ')"
  local line path
  while read -r line; do
    path=${line#*=> }; path=${path% (*}
    [ "$(dirname "$(realpath "$path")")" = "$dir" ] || fail "$file: $line (not from $dir)"
  done < <(grep 'libglassbench_' <<< "$out")
  grep -q 'libglassbench_' <<< "$out" || fail "$file needs no glassbench library"
}

# Every installed library under PREFIX: the versioned file with its SONAME and run-time path, the
# SONAME link, and no static archive; the programs' run-time paths reach them.
check_installed_libraries() {
  local prefix=$1 m lib
  for m in $libraries; do
    lib=$prefix/$libdir/libglassbench_$m.so.$version
    check_soname "$lib" "libglassbench_$m.so.$soversion"
    check_runpath "$lib" '$ORIGIN:$ORIGIN/glassbench'
    [ "$(readlink "$prefix/$libdir/libglassbench_$m.so.$soversion")" = "libglassbench_$m.so.$version" ] \
      || fail "no SONAME link libglassbench_$m.so.$soversion"
    [ ! -e "$prefix/$libdir/libglassbench_$m.a" ] || fail "static libglassbench_$m.a installed"
  done
  [ -f "$prefix/$libdir/glassbench/libglassbench_oiio.so" ] || fail "no image module in $libdir/glassbench"
  local rel
  rel=$(realpath --relative-to="$prefix/bin" "$prefix/$libdir" -m)
  for f in "$prefix/bin/glassbench" "$prefix/bin/glassbench-full"; do
    check_runpath "$f" "\$ORIGIN/$rel"
    check_resolves "$f" "$prefix/$libdir"
  done
}

# A user's project against the tree under PREFIX, with find_package and with pkg-config, then run
# on one small scene: the consumer's reference must equal the tree's `glassbench reference` pixel
# for pixel (one library, one deterministic renderer), its statistics must be `compare --json`'s
# number for number, and the tree's `compare -o` writes heatmaps through its image module.
check_consumer() {
  local prefix=$1 bin=$1/bin/glassbench
  cmake -S "$src/tests/package/consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_PREFIX_PATH="$prefix" > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "consumer configure"; }
  cmake --build "$work/consumer" -j 2 > "$work/build.log" 2>&1 || { cat "$work/build.log"; fail "consumer build"; }
  local pc_flags
  read -r -a pc_flags <<< "$(PKG_CONFIG_PATH=$prefix/$libdir/pkgconfig pkg-config --cflags --libs glassbench)"
  g++ -std=c++17 -O1 "$src/tests/package/consumer/compare_two.cpp" "${pc_flags[@]}" -o "$work/compare_two_pc" \
    || fail "pkg-config build"
  for f in "$work/consumer/compare_two" "$work/consumer/render_reference" "$work/compare_two_pc"; do
    check_resolves "$f" "$prefix/$libdir"
  done

  # 32 x 32 at one sample per pixel: the pipeline's whole path in well under a second.
  cat > "$work/scene.json" <<JSON
{"camera": {"width": 32, "height": 32},
 "environment": {"equirect": "$prefix/share/glassbench/env/courtyard.exr", "face_size": 64},
 "material": {"kind": "glass", "ior": 1.52},
 "reference": {"spp": 1}}
JSON
  (
    cd "$work"
    unset LD_LIBRARY_PATH
    "$bin" --version | grep -q "^glassbench" || fail "glassbench --version"
    "$bin" reference --scene scene.json -o cli_ref.exr > /dev/null
    "$bin" raster --scene scene.json --method fresnel -o raster.exr > /dev/null
    consumer/render_reference scene.json lib_ref.exr > /dev/null
    # Identical renders: RMSE exactly 0 (the CLI writes provenance attributes, not other pixels).
    "$bin" compare cli_ref.exr lib_ref.exr --json same.json > /dev/null
    local rmse
    rmse=$(jq '.regions.image.quantities.rmse' same.json)
    [ "$rmse" = 0 ] || fail "library reference differs from the CLI's: rmse $rmse"
    # The consumers' statistics are the CLI's, digit for digit (both print the same doubles).
    "$bin" compare cli_ref.exr raster.exr --json cli.json > /dev/null
    consumer/compare_two cli_ref.exr raster.exr | tail -1 > lib.json
    ./compare_two_pc cli_ref.exr raster.exr | tail -1 > pc.json
    diff <(jq '.regions' cli.json) <(jq '.regions' lib.json) > /dev/null || fail "consumer's statistics differ from compare --json"
    diff <(jq '.regions' cli.json) <(jq '.regions' pc.json) > /dev/null || fail "pkg-config consumer's statistics differ"
    local flip
    flip=$(jq '.regions.image.maps.flip.mean' cli.json)
    awk -v f="$flip" 'BEGIN { exit !(f > 0) }' || fail "fresnel against the reference has no FLIP error ($flip)"
    # The image module loads from the tree: a heatmap is written through OIIO.
    "$bin" compare cli_ref.exr raster.exr -o maps > /dev/null
    ls maps/*.png > /dev/null || fail "no heatmap written"
  ) || exit 1
}

# The tree's Python module imports from PREFIX (its run-time path reaches the tree's libraries) and
# computes a comparison. Skipped only when this build has no Python module (GLASSBENCH_PYTHON=OFF).
check_python() {
  local prefix=$1
  [ -n "$python" ] || return 0
  local dir=$prefix/$python_dir
  ls "$dir"/glassbench*.so > /dev/null 2>&1 || fail "no Python module in $python_dir"
  check_resolves "$(echo "$dir"/glassbench*.so)" "$prefix/$libdir"
  env -u LD_LIBRARY_PATH PYTHONPATH="$dir" "$python" -c '
import sys, numpy, glassbench
assert glassbench.__file__.startswith(sys.argv[1]), glassbench.__file__
a = numpy.full((8, 8, 3), 0.5, numpy.float32)
s = glassbench.compare(a, a + 0.25)
# Every pixel differs by 0.25 (exact in float32): the absolute-difference map is 0.25 throughout.
image = s["stats"]["regions"]["image"]
assert image["maps"]["abs"]["mean"] == 0.25 and image["maps"]["abs"]["max"] == 0.25, image["maps"]["abs"]
' "$dir" || fail "python module from $python_dir"
}

#!/usr/bin/env bash
# The drop-in, as a user would use it: install glff into a prefix, build an unchanged OSMesa C
# program once against Mesa (-lOSMesa) and once with `pkg-config glff-osmesa`, both also linking
# Debian's libGLU, and require byte-identical colour and depth buffers. Then a CMake project that
# uses find_package(glff) with both targets.
set -euo pipefail
build_dir=$1
src_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
prog="$src_dir/tests/dropin/osmesa_program.c"
cc "$prog" -o "$work/with_mesa" -lOSMesa -lGLU
# shellcheck disable=SC2046
cc "$prog" -o "$work/with_glff" $(pkg-config --cflags --libs glff-osmesa) -lGLU
"$work/with_mesa" "$work/mesa.rgba"
"$work/with_glff" "$work/glff.rgba" | tee "$work/renderer.txt"
grep -q glff "$work/renderer.txt" || { echo "FAIL: the glff build did not run glff"; exit 1; }
# (ldd's output is captured first: grep -q closing the pipe early would fail it under pipefail)
libs=$(ldd "$work/with_glff")
if ! grep -q libglff-osmesa <<<"$libs"; then echo "FAIL: not linked to glff"; exit 1; fi
if cmp -s "$work/mesa.rgba" "$work/glff.rgba"; then
  echo "drop-in: identical colour and depth buffers ($(stat -c %s "$work/glff.rgba") bytes)"
else
  n=$(cmp -l "$work/mesa.rgba" "$work/glff.rgba" | wc -l)
  echo "FAIL: $n bytes differ between the Mesa and glff builds"
  exit 1
fi
cmake -S "$src_dir/tests/dropin" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/osmesa_program" "$work/consumer.rgba" >/dev/null
cmp -s "$work/consumer.rgba" "$work/glff.rgba" || { echo "FAIL: find_package build differs"; exit 1; }
"$work/consumer/cxx_program"
echo "find_package(glff): glff::osmesa and glff::glff build and run"

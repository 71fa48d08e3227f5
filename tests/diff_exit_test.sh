#!/usr/bin/env bash
# glff-diff's exit status is diff(1)'s: 0 within tolerance, 1 different, 2 trouble; and the
# known-differences list fails the run both for an unlisted difference and a listed match.
set -uo pipefail
tool=$1
scenes=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
expect() {  # expected-status description command...
  local want=$1 what=$2; shift 2
  "$@" >"$work/out.txt" 2>&1
  local got=$?
  if [ "$got" -ne "$want" ]; then echo "FAIL: $what: exit $got, expected $want"; cat "$work/out.txt"; fail=1;
  else echo "ok: $what (exit $got)"; fi
}
expect 0 "a matching scene" "$tool" --quiet --no-images --out "$work/a" --only lecture/01-lambert.scene "$scenes"
# softpipe's rasterizer differs from llvmpipe's, so glff (llvmpipe's rules) differs from it.
expect 1 "a differing scene (against softpipe)" "$tool" --quiet --no-images --driver softpipe --out "$work/b" \
  --only primitives/quads-unclipped.scene "$scenes"
mkdir -p "$work/s"
cp "$scenes/primitives/quads-unclipped.scene" "$work/s/q.scene"
sed -i '1i // @tolerance max=255 pixels=100000 reason="softpipe rasterizes with other rules"' "$work/s/q.scene"
expect 0 "a difference within the scene's tolerance" "$tool" --quiet --no-images --driver softpipe --out "$work/c" "$work/s"
printf 'glEnable(GL_LIGHTING;\n' > "$work/s/bad.scene"
expect 2 "a scene that does not parse" "$tool" --quiet --no-images --out "$work/d" --only bad.scene "$work/s"
rm "$work/s/bad.scene"
mkdir -p "$work/k"
cp "$scenes/lecture/01-lambert.scene" "$work/k/l.scene"
echo 'l.scene max=1 pixels=1 listed but matches' > "$work/k/known-differences.txt"
expect 1 "a listed difference that now matches" "$tool" --quiet --no-images --out "$work/e" "$work/k"
exit $fail

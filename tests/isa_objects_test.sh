#!/bin/sh
# The per-instruction-set objects (glff/vertex_avx2.cpp, vertex_avx512.cpp, raster_avx2.cpp, compiled with
# -mavx2 / -mavx512f) may define no function but their entry points: an inline function or template
# they emitted out of line could be picked by the linker for the whole library, and would then run
# AVX-512 instructions on a CPU without them. (Data is harmless: the same bytes whoever emits
# them.) Global and weak text symbols (T, W, i) are checked. Arguments: the library's object files.
status=0
found=0
for obj in "$@"; do
  case "$obj" in
    *vertex_avx2.cpp.o|*vertex_avx512.cpp.o|*raster_avx2.cpp.o) ;;
    *) continue ;;
  esac
  found=$((found + 1))
  extra=$(nm -C --defined-only "$obj" | awk '$2 ~ /^[TWi]$/' | grep -v 'glff::\(vertexKernelsAvx2\|vertexKernelsAvx512\|spanShaderAvx2\|smallTriangleShaderAvx2\)(bool)')
  if [ -n "$extra" ]; then
    echo "$obj defines symbols other than its entry point:"
    echo "$extra"
    status=1
  fi
done
[ "$found" -eq 3 ] || { echo "expected the three per-ISA objects, found $found"; exit 1; }
exit $status

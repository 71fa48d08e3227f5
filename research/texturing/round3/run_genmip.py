#!/usr/bin/python3
"""GL_GENERATE_MIPMAP (SGIS): set it, upload level 0, read every level back with
glGetTexImage and compare with candidate models of how st/mesa + llvmpipe build the
lower levels.

 blit : util_gen_mipmap -> pipe->blit -> util_blitter: level i is drawn from level i-1
        with the 8-bit AoS LINEAR sampler, CLAMP_TO_EDGE, at the destination pixel
        centres: s = (x + 0.5) / dst_w  (t likewise); see mipmodel / RULES.md 3.
 box  : _mesa_generate_mipmap software fallback: (a+b+c+d+2)>>2 of texel pairs.

usage: run_genmip.py [seed] [mode]     mode glgen: use glGenerateMipmap instead of the
                                       SGIS flag (same st_generate_mipmap)"""
import os as _os, sys as _sys
_sys.path.insert(0, _os.path.join(_os.path.dirname(_os.path.abspath(__file__)), '..'))  # model.py, run_persp.py
import subprocess, sys, os
import numpy as np
from model import F, lerp8
HERE = os.path.dirname(os.path.abspath(__file__))
GL_ALPHA, GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY = 0x1906, 0x1907, 0x1908, 0x1909, 0x190A, 0x8049
GL_GENERATE_MIPMAP = 0x8191
NC = {GL_ALPHA: 1, GL_RGB: 3, GL_RGBA: 4, GL_LUMINANCE: 1, GL_LUMINANCE_ALPHA: 2}
FN = {GL_ALPHA: 'A', GL_RGB: 'RGB', GL_RGBA: 'RGBA', GL_LUMINANCE: 'L', GL_LUMINANCE_ALPHA: 'LA', GL_INTENSITY: 'I'}




def lin_index(c, n):
    """8-bit AoS linear, CLAMP_TO_EDGE (RULES.md 3)."""
    k = int(np.rint(F(F(c) * F(n * 256)))) - 128
    w = k & 255; i0 = k >> 8
    if 0 <= i0 < n - 1:
        return i0, i0 + 1, w
    i0 = min(max(i0, 0), n - 1)
    return i0, i0, w


def blit_level(src, dw, dh, coord):
    sh, sw, nc = src.shape
    dst = np.zeros((dh, dw, nc), np.uint8)
    for y in range(dh):
        j0, j1, wt = lin_index(coord(y, dh), sh)
        for x in range(dw):
            i0, i1, ws = lin_index(coord(x, dw), sw)
            for k in range(nc):
                a, b, c, d = int(src[j0, i0, k]), int(src[j0, i1, k]), int(src[j1, i0, k]), int(src[j1, i1, k])
                dst[y, x, k] = lerp8(wt, lerp8(ws, a, b), lerp8(ws, c, d))
    return dst


def box_level(src, dw, dh):
    sh, sw, nc = src.shape
    dst = np.zeros((dh, dw, nc), np.uint8)
    for y in range(dh):
        y0 = min(2 * y, sh - 1); y1 = min(2 * y + 1, sh - 1)
        for x in range(dw):
            x0 = min(2 * x, sw - 1); x1 = min(2 * x + 1, sw - 1)
            v = src[y0, x0].astype(int) + src[y0, x1] + src[y1, x0] + src[y1, x1]
            dst[y, x] = (v + 2) >> 2
    return dst


COORDS = {
    'blit': lambda x, n: F(F(F(x) + F(0.5)) / F(n)),
}

if __name__ == "__main__":
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    mode = sys.argv[2] if len(sys.argv) > 2 else 'sgis'
    rng = np.random.default_rng(seed)
    sizes = [(2, 2), (4, 4), (8, 8), (16, 16), (32, 8), (1, 8), (8, 1), (3, 3), (5, 5), (7, 3), (6, 10), (13, 9), (21, 4), (17, 31), (64, 48)]
    fmts = [GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA]
    tot = {'blit': 0, 'box': 0}; ntex = 0; ntexel = 0; l0bad = 0; l0n = 0
    per = {}
    for fmt in fmts:
        for (w, h) in sizes:
            nc = NC[fmt]
            data = rng.integers(0, 256, size=(h, w, nc)).astype(np.uint8)
            sc = ["fb 4 4", "newtex"]
            if mode == 'sgis':
                sc.append(f"texi {GL_GENERATE_MIPMAP} 1")
            sc.append(f"level 0 {w} {h} {fmt} {fmt} " + " ".join(str(int(x)) for x in data.reshape(-1)))
            if mode == 'glgen':
                sc.append("genmipext")
            outp = os.path.join(HERE, f"o_gm_{os.getpid()}.bin")
            sc += [f"dumplevels {fmt} {outp}", "end"]
            scf = os.path.join(HERE, f"sc_gm_{os.getpid()}.txt")
            open(scf, "w").write("\n".join(sc) + "\n")
            subprocess.run([os.path.join(HERE, "texprobe"), scf, "/dev/null"], check=True)
            b = open(outp, 'rb').read()
            got = {}; pos = 0
            while pos < len(b):
                nl = b.index(b'\n', pos)
                L, lw, lh = (int(x) for x in b[pos:nl].split()); pos = nl + 1
                n = lw * lh * nc
                got[L] = np.frombuffer(b[pos:pos + n], np.uint8).reshape(lh, lw, nc); pos += n
            ntex += 1
            l0n += data.size; l0bad += int(np.sum(got[0] != data))
            for model in ('blit', 'box'):
                cur = data
                for L in range(1, max(got) + 1):
                    dw, dh = got[L].shape[1], got[L].shape[0]
                    cur = blit_level(cur, dw, dh, COORDS['blit']) if model == 'blit' else box_level(cur, dw, dh)
                    bad = int(np.sum(cur != got[L]))
                    tot[model] += bad
                    key = (model, FN[fmt])
                    per.setdefault(key, [0, 0]); per[key][0] += cur.size; per[key][1] += bad
                    if model == 'blit':
                        ntexel += cur.size
                    if bad and model == 'blit' and per[key][1] == bad:
                        print(f"  blit mismatch {FN[fmt]} {w}x{h} level {L} ({dw}x{dh}): {bad} of {cur.size} values")
            print(f"{FN[fmt]:4s} {w:2d}x{h:2d}: levels {sorted(got)}  level-0 readback equal: {np.array_equal(got[0], data)}")
    for k, v in sorted(per.items()):
        print(f"model {k[0]:4s} {k[1]:4s}: {v[0]} values, mismatches {v[1]}")
    print(f"TOTAL textures {ntex}, generated values {ntexel}; level-0 readback mismatches {l0bad} of {l0n}; "
          f"blit-model mismatches {tot['blit']}, box-model mismatches {tot['box']}")

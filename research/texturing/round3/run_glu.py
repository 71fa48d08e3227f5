#!/usr/bin/python3
"""gluBuild2DMipmaps (libGLU 9.0.2, SGI code): read every level back with glGetTexImage and
compare with a software 2x2 box filter (a+b+c+d+2)>>2 of the previous level; when the
previous level is 1 texel wide or high (GLU's halve1Dimage) the filter is (a+b)>>1
(env GLU1D=round tries (a+b+1)>>1 instead).  POT sizes only: for NPOT
sizes GLU first rescales level 0 with gluScaleImage (reported, not modelled).
usage: run_glu.py [seed]"""
import os as _os, sys as _sys
_sys.path.insert(0, _os.path.join(_os.path.dirname(_os.path.abspath(__file__)), '..'))  # model.py, run_persp.py
import subprocess, sys, os
import numpy as np
import run_genmip as G
HERE = os.path.dirname(os.path.abspath(__file__))
def glu_level(src, dw, dh):
    sh, sw, nc = src.shape
    if sh > 1 and sw > 1:
        return G.box_level(src, dw, dh)
    a = src.reshape(-1, nc).astype(int)
    r = 1 if os.environ.get("GLU1D") == "round" else 0
    out = (a[0:2 * (len(a) // 2):2] + a[1:2 * (len(a) // 2):2] + r) >> 1
    return out.astype(np.uint8).reshape(dh, dw, nc)


seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
rng = np.random.default_rng(seed)
tot = n = 0
for fmt in (G.GL_RGBA, G.GL_RGB, G.GL_LUMINANCE, G.GL_LUMINANCE_ALPHA, G.GL_ALPHA):
    for (w, h) in ((2, 2), (8, 8), (16, 4), (1, 8), (8, 1), (32, 32), (12, 5)):
        nc = G.NC[fmt]
        data = rng.integers(0, 256, size=(h, w, nc)).astype(np.uint8)
        outp = os.path.join(HERE, f"o_glu_{os.getpid()}.bin")
        sc = ["fb 4 4", "newtex", f"glubuild {w} {h} {fmt} {fmt} " + " ".join(str(int(x)) for x in data.reshape(-1)),
              f"dumplevels {fmt} {outp}", "end"]
        scf = os.path.join(HERE, f"sc_glu_{os.getpid()}.txt")
        open(scf, "w").write("\n".join(sc) + "\n")
        subprocess.run([os.path.join(HERE, "texprobe_glu"), scf, "/dev/null"], check=True)
        b = open(outp, 'rb').read(); got = {}; pos = 0
        while pos < len(b):
            nl = b.index(b'\n', pos)
            L, lw, lh = (int(x) for x in b[pos:nl].split()); pos = nl + 1
            m = lw * lh * nc
            got[L] = np.frombuffer(b[pos:pos + m], np.uint8).reshape(lh, lw, nc); pos += m
        sizes = [got[L].shape[1::-1] for L in sorted(got)]
        if (w & (w - 1)) or (h & (h - 1)):
            print(f"{G.FN[fmt]:4s} {w}x{h} (NPOT): level sizes {sizes}, level 0 equal to input: "
                  f"{got[0].shape == data.shape and np.array_equal(got[0], data)}")
            continue
        cur = data; bad = 0
        if not np.array_equal(got[0], data):
            bad += 1
        for L in range(1, max(got) + 1):
            cur = glu_level(cur, got[L].shape[1], got[L].shape[0])
            bad += int(np.sum(cur != got[L])); n += cur.size
        tot += bad
        print(f"{G.FN[fmt]:4s} {w}x{h}: levels {sorted(got)} box-model mismatching values {bad}")
print(f"TOTAL generated values {n}, mismatches {tot}")

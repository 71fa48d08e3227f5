#!/usr/bin/python3
"""BLEND / ADD on perspective triangles with per-vertex colours (colour and texcoord
interpolation from run_persp.py's verified model).  usage: run_envpersp.py [seed]"""
import subprocess, sys, os
import numpy as np
import run_persp as P
from model import *
from envmodel import *
HERE = os.path.dirname(os.path.abspath(__file__))
W = H = 64
rng = np.random.default_rng(int(sys.argv[1]) if len(sys.argv) > 1 else 11)
NCOMP = {GL_RGBA: 4, GL_RGB: 3, GL_LUMINANCE: 1, GL_ALPHA: 1, GL_INTENSITY: 1, GL_LUMINANCE_ALPHA: 2}
tot = n = 0
for fmt in NCOMP:
    for env in (GL_BLEND, GL_ADD):
        for filt in (GL_NEAREST, GL_LINEAR):
            tw, th = 16, 8
            data = rng.integers(0, 256, size=(th, tw, NCOMP[fmt]))
            tex = [[tuple(int(x) for x in data[j][i]) for i in range(tw)] for j in range(th)]
            envc = [float(F(x)) for x in rng.uniform(0, 1, 4)]
            vs = []
            for k in range(3):
                w = F(rng.uniform(0.4, 5.0))
                x = F(rng.uniform(-0.95, 0.95) * w); y = F(rng.uniform(-0.95, 0.95) * w)
                st = [F(rng.uniform(-1.5, 2.5)), F(rng.uniform(-1.5, 2.5)), F(0), F(rng.uniform(0.5, 2))]
                col = [F(x) for x in rng.uniform(0, 1, 4)]
                vs.append(((x, y, F(0), w), st, col))
            sc = [f"fb {W} {H}", f"tex {tw} {th} {fmt} {GL_LUMINANCE if fmt == GL_INTENSITY else fmt}",
                  " ".join(str(int(x)) for x in data.reshape(-1)), f"filter {filt} {filt}",
                  f"wrap {GL_REPEAT} {GL_REPEAT}", f"env {env}", "envcolor " + " ".join(float(c).hex() for c in envc),
                  "identity", "tris 1"]
            for (v, st, col) in vs:
                sc.append(" ".join(float(c).hex() for c in list(v) + list(st) + list(col)))
            sc.append("end")
            scf = os.path.join(HERE, f"sc_ep_{os.getpid()}.txt"); of = os.path.join(HERE, f"o_ep_{os.getpid()}.rgba")
            open(scf, "w").write("\n".join(sc) + "\n")
            subprocess.run([os.path.join(HERE, "texprobe"), scf, of], check=True)
            img = np.fromfile(of, dtype=np.uint8).reshape(H, W, 4)
            verts = [{'pos': P.vertex_window(v), 'attr': {'tc': st, 'col': col}} for (v, st, col) in vs]
            coefs = P.setup(verts)
            if coefs is None:
                continue
            bad = cnt = 0
            for gy in range(H):
                for gx in range(W):
                    a = P.interp(coefs, gx, gy)
                    got = tuple(int(c) for c in img[H - 1 - gy, gx])
                    if got == (0, 0, 0, 0):
                        continue   # not covered (or a genuine 0,0,0,0: compared below anyway for covered)
                    rq = F(F(1) / a[('tc', 3)])
                    s, t = F(a[('tc', 0)] * rq), F(a[('tc', 1)] * rq)
                    col = tuple(F(min(max(a[('col', c)], F(0)), F(1))) for c in range(4))
                    exp = to_u8(texenv_ba(env, fmt, sample(tex, fmt, s, t, filt, GL_REPEAT, GL_REPEAT), col, envc))
                    cnt += 1; bad += exp != got
            n += cnt; tot += bad
            print(fmt, env, filt, f"{cnt - bad}/{cnt}")
print(f"pixels {n}, TOTAL mismatches {tot}")

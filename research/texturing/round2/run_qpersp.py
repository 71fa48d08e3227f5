#!/usr/bin/python3
"""q != 1 on perspective triangles (clip-space vertices, per-vertex q): uses the verified
setup/interpolation model of run_persp.py; counts pixels where s*(1/q) and s/q predict
different bytes, and checks both against llvmpipe.  usage: run_qpersp.py [seed]"""
import subprocess, sys, os
import numpy as np
import run_persp as P
from model import *
HERE = os.path.dirname(os.path.abspath(__file__))
W = H = 64
rng = np.random.default_rng(int(sys.argv[1]) if len(sys.argv) > 1 else 3)

def one(filt, tw, th):
    data = rng.integers(0, 256, size=(th, tw, 4)); data[..., 3] = 255
    tex = [[tuple(int(x) for x in data[j][i]) for i in range(tw)] for j in range(th)]
    vs = []
    for k in range(3):
        w = F(rng.uniform(0.4, 5.0))
        x = F(rng.uniform(-0.95, 0.95) * w); y = F(rng.uniform(-0.95, 0.95) * w)
        q = F(rng.uniform(0.3, 3.0))
        st = [F(rng.uniform(-1.5, 2.5)), F(rng.uniform(-1.5, 2.5)), F(0), q]
        vs.append(((x, y, F(0), w), st, [F(1)] * 4))
    sc = [f"fb {W} {H}", f"tex {tw} {th} {GL_RGBA} {GL_RGBA}", " ".join(str(int(x)) for x in data.reshape(-1)),
          f"filter {filt} {filt}", f"wrap {GL_REPEAT} {GL_REPEAT}", f"env {GL_REPLACE}", "identity", "tris 1"]
    for (v, st, col) in vs:
        sc.append(" ".join(float(c).hex() for c in list(v) + list(st) + list(col)))
    sc.append("end")
    scf = os.path.join(HERE, f"sc_qp_{os.getpid()}.txt"); of = os.path.join(HERE, f"o_qp_{os.getpid()}.rgba")
    open(scf, "w").write("\n".join(sc) + "\n")
    subprocess.run([os.path.join(HERE, "texprobe"), scf, of], check=True)
    img = np.fromfile(of, dtype=np.uint8).reshape(H, W, 4)
    verts = [{'pos': P.vertex_window(v), 'attr': {'tc': st}} for (v, st, col) in vs]
    coefs = P.setup(verts)
    n = differ = bad_rcp = bad_div = 0
    if coefs is None:
        return 0, 0, 0, 0
    for gy in range(H):
        for gx in range(W):
            got = tuple(int(c) for c in img[H - 1 - gy, gx])
            if got[3] == 0:
                continue
            a = P.interp(coefs, gx, gy)
            s, t, q = a[('tc', 0)], a[('tc', 1)], a[('tc', 3)]
            rq = F(F(1) / q)
            e1 = texenv(GL_REPLACE, GL_RGBA, sample(tex, GL_RGBA, F(s * rq), F(t * rq), filt, GL_REPEAT, GL_REPEAT), (1, 1, 1, 1))
            e2 = texenv(GL_REPLACE, GL_RGBA, sample(tex, GL_RGBA, F(s / q), F(t / q), filt, GL_REPEAT, GL_REPEAT), (1, 1, 1, 1))
            n += 1; differ += e1 != e2; bad_rcp += e1 != got; bad_div += e2 != got
    return n, differ, bad_rcp, bad_div

tot = [0, 0, 0, 0]
for filt, tw, th in ((GL_NEAREST, 8192, 1), (GL_NEAREST, 1, 8192), (GL_LINEAR, 4096, 1), (GL_LINEAR, 1, 4096)):
    for rep in range(6):
        r = one(filt, tw, th)
        tot = [a + b for a, b in zip(tot, r)]
print(f"covered pixels {tot[0]}, pixels where s*(1/q) and s/q predict different bytes {tot[1]}; "
      f"mismatches: s*(1/q) {tot[2]}, s/q {tot[3]}")

#!/usr/bin/python3
"""q != 1: one-pixel quads with constant (s,t,0,q) chosen so that s*(1/q) and s/q fall on
different texels (nearest) or different 8-bit weights (linear).  usage: run_q.py [seed]"""
import subprocess, sys, os
import numpy as np
from model import *
HERE = os.path.dirname(os.path.abspath(__file__))
W = H = 64
rng = np.random.default_rng(int(sys.argv[1]) if len(sys.argv) > 1 else 1)

def find(n, tw, filt):
    out = []
    while len(out) < n:
        q = F(rng.uniform(0.25, 4.0)) if rng.integers(0, 2) else F(rng.uniform(-4.0, -0.25))
        if filt == GL_NEAREST:
            k = rng.integers(1, tw); target = k / tw
        else:
            k = rng.integers(1, tw * 256); target = (k + 0.5) / (tw * 256)
        s0 = F(target * float(q))
        for d in range(-4, 5):
            s = s0
            for _ in range(abs(d)):
                s = np.nextafter(s, F(np.inf) if d > 0 else F(-np.inf))
            a = F(s * F(F(1) / q)); b = F(s / q)
            if filt == GL_NEAREST:
                diff = np.floor(F(a * F(tw))) != np.floor(F(b * F(tw)))
            else:
                diff = np.rint(F(a * F(tw * 256))) != np.rint(F(b * F(tw * 256)))
            if diff:
                out.append((s, q)); break
    return out

def run(filt, tw, variant):
    data = rng.integers(0, 256, size=(1, tw, 4)); data[..., 3] = 255
    tex = [[tuple(int(x) for x in data[0][i]) for i in range(tw)]]
    pts = find(W * H, tw, filt)
    lines = [f"fb {W} {H}", f"tex {tw} 1 {GL_RGBA} {GL_RGBA}", " ".join(str(int(x)) for x in data.reshape(-1)),
             f"filter {filt} {filt}", f"wrap {GL_REPEAT} {GL_REPEAT}", f"env {GL_REPLACE}", "ortho", f"pquads4 {W*H}"]
    for k, (s, q) in enumerate(pts):
        lines.append(f"{k % W} {k // W} {float(s).hex()} {float(F(0.5) * q).hex()} 0 {float(q).hex()} 1 1 1 1")
    lines.append("end")
    sc = os.path.join(HERE, f"sc_q_{os.getpid()}.txt"); of = os.path.join(HERE, f"o_q_{os.getpid()}.rgba")
    open(sc, "w").write("\n".join(lines) + "\n")
    subprocess.run([os.path.join(HERE, "texprobe"), sc, of], check=True)
    img = np.fromfile(of, dtype=np.uint8).reshape(H, W, 4)
    res = {}
    for v in ('s*(1/q)', 's/q'):
        bad = 0
        for k, (s, q) in enumerate(pts):
            sp = F(s * F(F(1) / q)) if v == 's*(1/q)' else F(s / q)
            tp = F(F(F(0.5) * q) * F(F(1) / q)) if v == 's*(1/q)' else F(F(F(0.5) * q) / q)
            exp = texenv(GL_REPLACE, GL_RGBA, sample(tex, GL_RGBA, sp, tp, filt, GL_REPEAT, GL_REPEAT), (1, 1, 1, 1))
            if exp != tuple(int(c) for c in img[k // W, k % W]):
                bad += 1
        res[v] = bad
    print(f"{'NEAREST' if filt == GL_NEAREST else 'LINEAR '} {tw}x1: {len(pts)} pixels where the two differ; "
          f"mismatches s*(1/q): {res['s*(1/q)']}, s/q: {res['s/q']}")
    return res['s*(1/q)']

tot = run(GL_NEAREST, 4096, None) + run(GL_NEAREST, 256, None) + run(GL_LINEAR, 1024, None) + run(GL_LINEAR, 64, None)
print("TOTAL mismatches of s*(1/q):", tot)

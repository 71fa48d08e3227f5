#!/usr/bin/python3
"""Axis-aligned rectangles (2 triangles, w=1, affine texcoords), the case
llvmpipe's 'linear'/rect fast paths look for.  Runs with an RGBA and a BGRA
OSMesa buffer and RGBA- or BGRA-ordered texture uploads.
usage: run_quad.py [seed]"""
import os, sys, subprocess
import numpy as np
from model import *
import run_persp
from run_persp import vertex_window, setup, interp
HERE = os.path.dirname(os.path.abspath(__file__))
W = H = 64
GL_BGRA = 0x80E1
rng = np.random.default_rng(int(sys.argv[1]) if len(sys.argv) > 1 else 5)

def run(fb_bgra, upload_bgra, filt, wrap, env, tw, th, nrect=4):
    data = rng.integers(0, 256, size=(th, tw, 4))
    tex = [[tuple(int(x) for x in data[j][i]) for i in range(tw)] for j in range(th)]
    up = data[..., [2, 1, 0, 3]] if upload_bgra else data
    fmt = GL_BGRA if upload_bgra else GL_RGBA
    bad = checked = 0; first = None
    for r in range(nrect):
        x0, x1 = sorted(rng.integers(0, W + 1, 2)); y0, y1 = sorted(rng.integers(0, H + 1, 2))
        if x1 - x0 < 2 or y1 - y0 < 2: continue
        s0, sx, sy = (F(v) for v in (rng.uniform(-1, 1), rng.uniform(-0.1, 0.1), rng.uniform(-0.02, 0.02)))
        t0, tx, ty = (F(v) for v in (rng.uniform(-1, 1), rng.uniform(-0.02, 0.02), rng.uniform(-0.1, 0.1)))
        col = [F(v) for v in rng.uniform(0, 1, 4)]; col[3] = F(1)
        corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        def vert(c):
            X, Y = c
            s = F(s0 + F(sx * F(X)) + F(sy * F(Y))); t = F(t0 + F(tx * F(X)) + F(ty * F(Y)))
            return ((F(X / 32 - 1), F(Y / 32 - 1), F(0), F(1)), [s, t, F(0), F(1)], col)
        vs = [vert(c) for c in corners]
        tris = [(vs[0], vs[1], vs[2]), (vs[0], vs[2], vs[3])]
        sc = [f"fb {W} {H}", f"tex {tw} {th} {GL_RGBA} {fmt}", " ".join(str(int(x)) for x in up.reshape(-1)),
              f"filter {filt} {filt}", f"wrap {wrap} {wrap}", f"env {env}", "identity", "tris 2"]
        for tri in tris:
            for (v, st, c) in tri:
                sc.append(" ".join(float(a).hex() for a in list(v) + list(st) + list(c)))
        sc.append("end")
        scene = os.path.join(HERE, f"scene_q_{os.getpid()}.txt"); outf = os.path.join(HERE, f"out_q_{os.getpid()}.rgba")
        open(scene, "w").write("\n".join(sc) + "\n")
        env_ = dict(os.environ)
        if fb_bgra: env_["TP_BGRA"] = "1"
        subprocess.run([os.path.join(HERE, "texprobe"), scene, outf], check=True, env=env_)
        img = np.fromfile(outf, dtype=np.uint8).reshape(H, W, 4)
        # pixel -> which triangle: use model coverage-free approach: evaluate both
        cfs = []
        for tri in tris:
            verts = [{'pos': vertex_window(v), 'attr': {'tc': st, 'col': c}} for (v, st, c) in tri]
            cfs.append(setup(verts))
        for gy in range(H):
            for gx in range(W):
                got = tuple(int(c) for c in img[H - 1 - gy, gx])
                if got[3] == 0: continue
                # GL pixel (gx, H-1-gy) centre; triangle 0 is below-right of the diagonal
                px, py = gx + 0.5, (H - 1 - gy) + 0.5
                u = (px - x0) / (x1 - x0); v_ = (py - y0) / (y1 - y0)
                exps = []
                for cf in cfs:
                    a = interp(cf, gx, gy)
                    rq = F(F(1) / a[('tc', 3)])
                    s, t = F(a[('tc', 0)] * rq), F(a[('tc', 1)] * rq)
                    c4 = tuple(F(min(max(a[('col', k)], F(0)), F(1))) for k in range(4))
                    exps.append(texenv(env, GL_RGBA, sample(tex, GL_RGBA, s, t, filt, wrap, wrap), c4))
                exp = exps[0] if u > v_ else exps[1]
                checked += 1
                if got != exp:
                    bad += 1
                    if first is None: first = (gx, gy, exps, got)
    print(f"quad fb={'BGRA' if fb_bgra else 'RGBA'} tex={'BGRA' if upload_bgra else 'RGBA'} "
          f"{tw}x{th} filt={filt:#x} wrap={wrap:#x} env={env:#x}: {checked-bad}/{checked} exact"
          + (f" first mismatch {first}" if first else ""))
    return bad

if __name__ == "__main__":
    tot = 0
    for fb in (False, True):
        for ub in (False, True):
            for filt in (GL_NEAREST, GL_LINEAR):
                tot += run(fb, ub, filt, GL_REPEAT, GL_REPLACE, 16, 16)
                tot += run(fb, ub, filt, GL_CLAMP_TO_EDGE, GL_MODULATE, 16, 16)
    print("TOTAL mismatching pixels:", tot)

#!/usr/bin/python3
"""min filter != mag filter, one level: per 2x2 quad (gallium pixel rows, quads at even x,y)
   rho = max(f32(W * max(|dsdx|,|dsdy|)), f32(H * max(|dtdx|,|dtdy|)))
   dsdx = s(TR) - s(TL), dsdy = s(BL) - s(TL)  (s after the 1/q divide, helper pixels included)
   minified (min filter) iff rho > 1, else mag filter.   usage: run_lod.py [seed] [variant]"""
import subprocess, sys, os
import numpy as np
import run_persp as P
from model import *
HERE = os.path.dirname(os.path.abspath(__file__))
W = H = 64
seed = int(sys.argv[1]) if len(sys.argv) > 1 else 5
variant = sys.argv[2] if len(sys.argv) > 2 else None
rng = np.random.default_rng(seed)

def stq(coefs, gx, gy):
    a = P.interp(coefs, gx, gy)
    rq = F(F(1) / a[('tc', 3)])
    return F(a[('tc', 0)] * rq), F(a[('tc', 1)] * rq)

def minified(coefs, gx, gy, tw, th):
    qx, qy = gx & ~1, gy & ~1
    if variant == 'perpixel':
        qx, qy = gx, gy
    s0, t0 = stq(coefs, qx, qy); s1, t1 = stq(coefs, qx + 1, qy); s2, t2 = stq(coefs, qx, qy + 1)
    dsdx, dsdy, dtdx, dtdy = F(s1 - s0), F(s2 - s0), F(t1 - t0), F(t2 - t0)
    if variant != 'approx' and variant != 'exact' and variant != 'ge' or variant == 'sq':
        # no rho approximation (rho squared): per axis f32(d*size)^2 summed, max over x/y
        a, b = F(dsdx * F(tw)), F(dtdx * F(th)); c, d = F(dsdy * F(tw)), F(dtdy * F(th))
        rho2 = max(F(F(a * a) + F(b * b)), F(F(c * c) + F(d * d)))
        return rho2 >= F(1) if variant == 'sqge' else rho2 > F(1)
    if variant == 'exact':   # true GL rho: max of lengths
        rx = np.hypot(float(dsdx) * tw, float(dtdx) * th); ry = np.hypot(float(dsdy) * tw, float(dtdy) * th)
        return max(rx, ry) > 1
    rs = F(F(tw) * max(abs(dsdx), abs(dsdy))); rt = F(F(th) * max(abs(dtdx), abs(dtdy)))
    rho = max(rs, rt)
    if variant == 'ge':
        return rho >= 1
    return rho > F(1)

def rho_diag(coefs, gx, gy, tw, th):
    qx, qy = gx & ~1, gy & ~1
    P_ = {(dx, dy): stq(coefs, qx + dx, qy + dy) for dx in (0, 1) for dy in (0, 1)}
    out = {}
    for name, (a, b, c) in {'TL': ((0,0),(1,0),(0,1)), 'BL': ((0,1),(1,1),(0,0)), 'TR': ((1,0),(0,0),(1,1)), 'BR': ((1,1),(0,1),(1,0))}.items():
        s0,t0 = P_[a]; s1,t1 = P_[b]; s2,t2 = P_[c]
        rs = F(F(tw) * max(abs(F(s1-s0)), abs(F(s2-s0)))); rt = F(F(th) * max(abs(F(t1-t0)), abs(F(t2-t0))))
        out[name] = round(float(max(rs, rt)), 4)
    return out

def clamp_lin(c, n):
    u = F(c * F(n)); u = min(max(u, F(0)), F(n)); u = F(u - F(0.5))
    i0 = int(np.floor(u)); w = F(u - F(i0))
    return i0, i0 + 1, w

def sample_both(tex, s, t, linear, border):
    """float path (lp_build_sample_mipmap_both, lp_build_sample_image_linear with linear_mask):
    linear lanes: the ordinary linear filter; other lanes: weight = (frac > 0.5) ? 1 : 0."""
    th, tw = len(tex), len(tex[0])
    s, t = daz(s), daz(t)
    i0, i1, ws = clamp_lin(s, tw); j0, j1, wt = clamp_lin(t, th)
    if not linear:
        ws = F(1) if ws > F(0.5) else F(0); wt = F(1) if wt > F(0.5) else F(0)
    bc = tuple(F(min(max(x, 0.0), 1.0)) for x in border)
    def fetch(j, i):
        if i < 0 or i >= tw or j < 0 or j >= th:
            return bc
        return tuple(u8_to_f(x) for x in texel_rgba8(GL_RGBA, tex[j][i]))
    a, b, c, d = fetch(j0, i0), fetch(j0, i1), fetch(j1, i0), fetch(j1, i1)
    lerp = lambda w, x, y: fma32(w, F(y - x), x)
    return tuple(lerp(wt, lerp(ws, a[k], b[k]), lerp(ws, c[k], d[k])) for k in range(4))

def one(minf, magf, wrap, tw, th, stats, verts_in=None):
    data = rng.integers(0, 256, size=(th, tw, 4)); data[..., 3] = 255
    tex = [[tuple(int(x) for x in data[j][i]) for i in range(tw)] for j in range(th)]
    vs = []
    span = float(rng.choice([0.5, 1.0, 2.0, 4.0]))
    proj = rng.integers(0, 2)
    for k in range(3):
        w = F(rng.uniform(0.4, 5.0))
        x = F(rng.uniform(-0.95, 0.95) * w); y = F(rng.uniform(-0.95, 0.95) * w)
        q = F(rng.uniform(0.5, 2.0)) if proj else F(1)
        st = [F(rng.uniform(-span / 2, span)), F(rng.uniform(-span / 2, span)), F(0), q]
        vs.append(((x, y, F(0), w), st, [F(1)] * 4))
    if verts_in is not None:
        vs = verts_in
    sc = [f"fb {W} {H}", f"tex {tw} {th} {GL_RGBA} {GL_RGBA}", " ".join(str(int(x)) for x in data.reshape(-1)),
          f"filter {minf} {magf}", f"wrap {wrap} {wrap}", f"env {GL_REPLACE}", "border 0.2 0.4 0.6 1", "identity", "tris 1"]
    for (v, st, col) in vs:
        sc.append(" ".join(float(c).hex() for c in list(v) + list(st) + list(col)))
    sc.append("end")
    scf = os.path.join(HERE, f"sc_lod_{os.getpid()}.txt"); of = os.path.join(HERE, f"o_lod_{os.getpid()}.rgba")
    open(scf, "w").write("\n".join(sc) + "\n")
    subprocess.run([os.path.join(HERE, "texprobe"), scf, of], check=True)
    img = np.fromfile(of, dtype=np.uint8).reshape(H, W, 4)
    verts = [{'pos': P.vertex_window(v), 'attr': {'tc': st}} for (v, st, col) in vs]
    coefs = P.setup(verts)
    if coefs is None:
        return
    for gy in range(H):
        for gx in range(W):
            got = tuple(int(c) for c in img[H - 1 - gy, gx])
            if got[3] == 0:
                continue
            s, t = stq(coefs, gx, gy)
            mn = minified(coefs, gx, gy, tw, th)
            filt = minf if mn else magf
            exp = texenv(GL_REPLACE, GL_RGBA, sample(tex, GL_RGBA, s, t, filt, wrap, wrap, (0.2, 0.4, 0.6, 1)), (1, 1, 1, 1))
            if wrap == GL_CLAMP and variant != 'noboth':
                # 8-wide vector = two horizontally adjacent quads (x aligned to 4, y to 2)
                vx = gx & ~3
                lin = [(minified(coefs, vx + 2 * k, gy, tw, th) == (minf == GL_LINEAR)) for k in (0, 1)]
                if variant == 'vpair':
                    lin = [(minified(coefs, gx, (gy & ~3) + 2 * k, tw, th) == (minf == GL_LINEAR)) for k in (0, 1)]
                if variant == 'ownquad':
                    lin = [minified(coefs, gx, gy, tw, th) == (minf == GL_LINEAR)]
                if any(lin):
                    exp = texenv(GL_REPLACE, GL_RGBA, sample_both(tex, s, t, filt == GL_LINEAR, (0.2, 0.4, 0.6, 1)), (1, 1, 1, 1))
            other = texenv(GL_REPLACE, GL_RGBA, sample(tex, GL_RGBA, s, t, magf if mn else minf, wrap, wrap, (0.2, 0.4, 0.6, 1)), (1, 1, 1, 1))
            key = (minf, magf, wrap)
            st_ = stats.setdefault(key, [0, 0, 0, 0, 0])
            st_[0] += 1; st_[1] += mn; st_[2] += exp != got; st_[3] += exp != other
            if exp != got and st_[4] < 3:
                st_[4] += 1
                print("  mismatch", key, (gx, gy), "min" if mn else "mag", exp, got, "other", other, rho_diag(coefs, gx, gy, tw, th), (tw, th))

if __name__ == "__main__":
    stats = {}
    NAME = {GL_NEAREST: 'NEAREST', GL_LINEAR: 'LINEAR', GL_REPEAT: 'REPEAT', GL_CLAMP_TO_EDGE: 'CLAMP_TO_EDGE', GL_CLAMP: 'CLAMP'}
    ntri = int(os.environ.get("NTRI", "8"))
    for minf, magf in ((GL_LINEAR, GL_NEAREST), (GL_NEAREST, GL_LINEAR)):
        for wrap in (GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP):
            for rep in range(ntri):
                tw = int(rng.choice([4, 8, 16, 32, 5, 12, 20])); th = int(rng.choice([4, 8, 16, 32, 3, 10, 24]))
                one(minf, magf, wrap, tw, th, stats)
    tot = 0
    for k, v in stats.items():
        print(f"min {NAME[k[0]]:7s} mag {NAME[k[1]]:7s} {NAME[k[2]]:13s}: pixels {v[0]}, minified {v[1]}, "
              f"min/mag choice visible on {v[3]}, mismatches {v[2]}")
        tot += v[2]
    print("TOTAL mismatches:", tot)

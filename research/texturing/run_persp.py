#!/usr/bin/python3
"""Perspective triangles given directly in clip coordinates (identity
matrices), with per-vertex (s,t,r,q) and colours.  Models the draw viewport
transform, llvmpipe triangle setup (lp_state_setup.c) and fragment
interpolation (lp_bld_interp.c), the projective divide (nir_lower_tex
lower_txp: coord * frcp(q)), then the sampler/texenv model of model.py."""
import subprocess, sys, os
import numpy as np
from model import *

HERE = os.path.dirname(os.path.abspath(__file__))
W = H = 64
rng = np.random.default_rng(int(os.environ.get("SEED", sys.argv[1] if len(sys.argv) > 1 and sys.argv[1].isdigit() else 7)))


def vertex_window(v):
    x, y, z, w = (F(c) for c in v)
    oow = F(F(1) / w)                                   # draw_llvm generate_viewport
    xw = fma32(F(x * oow), F(W / 2), F(W / 2))
    yw = fma32(F(y * oow), F(-H / 2), F(H - H / 2))      # st flips y (Y_0_TOP)
    return xw, yw, oow


def snap(v):  # subpixel_snap(v - 0.5) with FIXED_ORDER 8, cvtps2dq
    return int(np.rint(F(F(v - F(0.5)) * F(256))))


def setup(verts):
    """verts: list of 3 dicts with pos (xw,yw,oow) and attribs dict name->4-vector.
    Returns (order, coefficient function)."""
    p = [v['pos'] for v in verts]
    X = [snap(q[0]) for q in p]; Y = [snap(q[1]) for q in p]
    area = (X[0] - X[1]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[0] - Y[1])
    if area == 0:
        return None
    if area < 0:   # triangle_both, flatshade_first == false
        verts = [verts[1], verts[0], verts[2]]
        p = [v['pos'] for v in verts]
    x0c = F(p[0][0] - F(0.5)); y0c = F(p[0][1] - F(0.5))
    dx01 = F(p[0][0] - p[1][0]); dy01 = F(p[0][1] - p[1][1])
    dx20 = F(p[2][0] - p[0][0]); dy20 = F(p[2][1] - p[0][1])
    e = F(dx01 * dy20); f = F(dy01 * dx20)
    ooa = F(F(1) / F(e - f))
    dx20o, dy20o = F(dx20 * ooa), F(dy20 * ooa)
    dx01o, dy01o = F(dx01 * ooa), F(dy01 * ooa)

    def coef(a0, a1, a2):
        da01 = F(a0 - a1); da20 = F(a2 - a0)
        dadx = F(F(da01 * dy20o) - F(da20 * dy01o))
        dady = F(F(da20 * dx01o) - F(da01 * dx20o))
        c0 = F(a0 - F(F(dadx * x0c) + F(dady * y0c)))
        return c0, dadx, dady
    coefs = {}
    # position w: linear interpolation of 1/w
    coefs['w'] = coef(p[0][2], p[1][2], p[2][2])
    for name in verts[0]['attr']:
        for c in range(4):
            a = [F(v['attr'][name][c] * v['pos'][2]) for v in verts]   # apply_perspective_corr
            coefs[(name, c)] = coef(*a)
    return coefs


def interp(coefs, px, py):
    def ev(cf):
        c0, dx, dy = cf
        a = fma32(dx, F(px), c0)
        return fma32(dy, F(py), a)
    w = ev(coefs['w'])
    oow = F(F(1) / w)                                    # lp_build_rcp -> fdiv
    out = {}
    for k, cf in coefs.items():
        if k == 'w':
            continue
        out[k] = F(ev(cf) * oow)
    return out


def run(filt, wrap, env, tw, th, ntri=6, projective=False, tag=""):
    data = rng.integers(0, 256, size=(th, tw, 4))
    data[..., 3] = 255
    tex = [[tuple(int(x) for x in data[j][i]) for i in range(tw)] for j in range(th)]
    tris = []
    for _ in range(ntri):
        vs = []
        for k in range(3):
            w = F(rng.uniform(0.4, 5.0))
            x = F(rng.uniform(-0.95, 0.95) * w); y = F(rng.uniform(-0.95, 0.95) * w)
            q = F(rng.uniform(0.5, 2.0)) if projective else F(1)
            st = [F(rng.uniform(-1.5, 2.5)), F(rng.uniform(-1.5, 2.5)), F(0), q]
            col = [F(rng.uniform(0, 1)), F(rng.uniform(0, 1)), F(rng.uniform(0, 1)), F(1)]
            vs.append(((x, y, F(0), w), st, col))
        tris.append(vs)
    lines = [f"fb {W} {H}", f"tex {tw} {th} {GL_RGBA} {GL_RGBA}",
             " ".join(str(int(x)) for x in data.reshape(-1)),
             f"filter {filt} {filt}", f"wrap {wrap} {wrap}", f"env {env}", "identity"]
    checked = bad = 0; first = None
    # render each triangle separately (one scene per triangle) to avoid overlap
    for ti, vs in enumerate(tris):
        sc = lines + ["tris 1"]
        for (v, st, col) in vs:
            sc.append(" ".join(float(c).hex() for c in list(v) + list(st) + list(col)))
        sc.append("end")
        scene = os.path.join(HERE, f"scene_pp_{os.getpid()}.txt"); outf = os.path.join(HERE, f"out_pp_{os.getpid()}.rgba")
        open(scene, "w").write("\n".join(sc) + "\n")
        subprocess.run([os.path.join(HERE, "texprobe"), scene, outf], check=True)
        img = np.fromfile(outf, dtype=np.uint8).reshape(H, W, 4)
        verts = []
        for (v, st, col) in vs:
            xw, yw, oow = vertex_window(v)
            verts.append({'pos': (xw, yw, oow), 'attr': {'tc': st, 'col': col}})
        coefs = setup(verts)
        if coefs is None:
            continue
        for gy in range(H):
            for gx in range(W):
                got = tuple(int(c) for c in img[H - 1 - gy, gx])
                if got[3] == 0:
                    continue        # not covered
                a = interp(coefs, gx, gy)
                s, t, q = a[('tc', 0)], a[('tc', 1)], a[('tc', 3)]
                rq = F(F(1) / q)
                s, t = F(s * rq), F(t * rq)
                col = tuple(a[('col', c)] for c in range(4))
                col = tuple(F(min(max(c, F(0)), F(1))) for c in col)
                exp = texenv(env, GL_RGBA, sample(tex, GL_RGBA, s, t, filt, wrap, wrap), col)
                checked += 1
                if exp != got:
                    bad += 1
                    if first is None:
                        first = (ti, gx, gy, float(s), float(t), exp, got)
    fn = {GL_NEAREST: 'NEAREST', GL_LINEAR: 'LINEAR'}[filt]
    wn = {GL_REPEAT: 'REPEAT', GL_CLAMP_TO_EDGE: 'CLAMP_TO_EDGE', GL_CLAMP: 'CLAMP'}[wrap]
    en = {GL_REPLACE: 'REPLACE', GL_MODULATE: 'MODULATE', GL_DECAL: 'DECAL'}[env]
    print(f"persp {tag:5s} {tw}x{th} {fn:7s} {wn:13s} {en:8s} q{'var' if projective else '=1'}: "
          f"{checked-bad}/{checked} exact" + (f" first mismatch {first}" if first else ""))
    return bad


if __name__ == "__main__":
    tot = 0
    tot += run(GL_NEAREST, GL_REPEAT, GL_REPLACE, 8192, 1, tag="s")
    tot += run(GL_NEAREST, GL_REPEAT, GL_REPLACE, 1, 8192, tag="t")
    tot += run(GL_LINEAR, GL_REPEAT, GL_REPLACE, 4096, 1, tag="s")
    tot += run(GL_LINEAR, GL_CLAMP_TO_EDGE, GL_REPLACE, 1, 4096, tag="t")
    tot += run(GL_NEAREST, GL_REPEAT, GL_MODULATE, 8192, 1, projective=True, tag="s")
    tot += run(GL_LINEAR, GL_REPEAT, GL_MODULATE, 64, 64, projective=True)
    tot += run(GL_LINEAR, GL_CLAMP, GL_MODULATE, 37, 23, projective=True)
    tot += run(GL_LINEAR, GL_REPEAT, GL_DECAL, 16, 16)
    print("TOTAL mismatching pixels:", tot)

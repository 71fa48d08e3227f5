#!/usr/bin/python3
"""Mipmapped 2D textures: random perspective triangles (strongly varying minification),
random per-level texel content, all four mipmap min filters x both mag filters x
REPEAT / CLAMP_TO_EDGE (8-bit path) / GL_CLAMP (float path), POT and NPOT sizes,
optional LOD bias / min/max LOD / base/max level.  Renders with OSMesa (texprobe) and
compares every covered pixel with mipmodel.py.

usage: run_mip.py [seed] [variant] [mode]      mode: basic (default) | params
env NTRI = triangles per configuration (default 2)."""
import os as _os, sys as _sys
_sys.path.insert(0, _os.path.join(_os.path.dirname(_os.path.abspath(__file__)), '..'))  # model.py, run_persp.py
import subprocess, sys, os
import numpy as np
import run_persp as P
import mipmodel as M
from model import F, texenv, GL_REPLACE, GL_RGBA, GL_NEAREST, GL_LINEAR, GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE
from mipmodel import (GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                      GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR)

HERE = os.path.dirname(os.path.abspath(__file__))
W = H = 64
GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD, GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL = 0x813A, 0x813B, 0x813C, 0x813D
GL_TEXTURE_LOD_BIAS, GL_TEXTURE_FILTER_CONTROL = 0x8501, 0x8500
GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER = 0x2801, 0x2800
NAME = {GL_NEAREST: 'N', GL_LINEAR: 'L', GL_NEAREST_MIPMAP_NEAREST: 'NMN', GL_LINEAR_MIPMAP_NEAREST: 'LMN',
        GL_NEAREST_MIPMAP_LINEAR: 'NML', GL_LINEAR_MIPMAP_LINEAR: 'LML',
        GL_REPEAT: 'REPEAT', GL_CLAMP_TO_EDGE: 'EDGE', GL_CLAMP: 'CLAMP'}
BORDER = (0.2, 0.4, 0.6, 1.0)


def mip_sizes(w, h):
    out = [(w, h)]
    while w > 1 or h > 1:
        w, h = max(1, w // 2), max(1, h // 2)
        out.append((w, h))
    return out


def render(lines):
    scf = os.path.join(HERE, f"sc_mip_{os.getpid()}.txt"); of = os.path.join(HERE, f"o_mip_{os.getpid()}.rgba")
    open(scf, "w").write("\n".join(lines) + "\n")
    subprocess.run([os.path.join(HERE, "texprobe"), scf, of], check=True)
    return np.fromfile(of, dtype=np.uint8).reshape(H, W, 4)


def one(rng, minf, magf, wrap, tw, th, stats, params=None, verts_in=None, key=None):
    params = params or {}
    sizes = mip_sizes(tw, th)
    levels = []
    for (w, h) in sizes:
        d = rng.integers(0, 256, size=(h, w, 4)).astype(np.uint8)
        d[..., 3] = rng.integers(1, 256, size=(h, w))          # alpha never 0: coverage test
        levels.append(d)
    if verts_in is not None:
        vs = verts_in
    else:
        vs = []
        span = float(rng.choice([1.0, 4.0, 16.0, 48.0]))
        proj = rng.integers(0, 2)
        for k in range(3):
            w = F(rng.uniform(0.3, 6.0))
            x = F(rng.uniform(-0.98, 0.98) * w); y = F(rng.uniform(-0.98, 0.98) * w)
            q = F(rng.uniform(0.5, 2.0)) if proj else F(1)
            st = [F(rng.uniform(-span / 2, span)), F(rng.uniform(-span / 2, span)), F(0), q]
            vs.append(((x, y, F(0), w), st, [F(1)] * 4))
    sc = [f"fb {W} {H}", "newtex"]
    for L, d in enumerate(levels):
        h, w = d.shape[:2]
        sc.append(f"level {L} {w} {h} {GL_RGBA} {GL_RGBA} " + " ".join(str(int(x)) for x in d.reshape(-1)))
    sc += [f"filter {minf} {magf}", f"wrap {wrap} {wrap}", f"env {GL_REPLACE}",
           "border " + " ".join(str(x) for x in BORDER), "identity"]
    if 'bias' in params: sc.append(f"texf {GL_TEXTURE_LOD_BIAS} {float(params['bias']).hex()}")
    if 'ubias' in params: sc.append(f"envf {GL_TEXTURE_FILTER_CONTROL} {GL_TEXTURE_LOD_BIAS} {float(params['ubias']).hex()}")
    if 'minlod' in params: sc.append(f"texf {GL_TEXTURE_MIN_LOD} {float(params['minlod']).hex()}")
    if 'maxlod' in params: sc.append(f"texf {GL_TEXTURE_MAX_LOD} {float(params['maxlod']).hex()}")
    if 'base' in params: sc.append(f"texi {GL_TEXTURE_BASE_LEVEL} {params['base']}")
    if 'maxlevel' in params: sc.append(f"texi {GL_TEXTURE_MAX_LEVEL} {params['maxlevel']}")
    sc.append("tris 1")
    for (v, st, col) in vs:
        sc.append(" ".join(float(c).hex() for c in list(v) + list(st) + list(col)))
    sc.append("end")
    img = render(sc)
    verts = [{'pos': P.vertex_window(v), 'attr': {'tc': st}} for (v, st, col) in vs]
    coefs = P.setup(verts)
    if coefs is None:
        return
    smp = M.Sampler(levels, GL_RGBA, minf, magf, wrap, wrap, BORDER,
                    tex_bias=params.get('bias', 0.0), unit_bias=params.get('ubias', 0.0),
                    min_lod=params.get('minlod', -1000.0), max_lod=params.get('maxlod', 1000.0),
                    base_level=params.get('base', 0), max_level=params.get('maxlevel', 1000))

    def stq(gx, gy):
        a = P.interp(coefs, gx, gy)
        rq = F(F(1) / a[('tc', 3)])
        return F(a[('tc', 0)] * rq), F(a[('tc', 1)] * rq)
    covered = [(gx, gy) for gy in range(H) for gx in range(W) if img[H - 1 - gy, gx][3] != 0]
    pred = M.sample_frame(smp, stq, covered, W, H)
    key = key or (NAME[minf], NAME[magf], NAME[wrap])
    stt = stats.setdefault(key, {'pix': 0, 'bad': 0, 'levels': {}, 'frac': 0, 'mag': 0, 'shown': 0})
    qcache = {}
    for (gx, gy) in covered:
        got = tuple(int(c) for c in img[H - 1 - gy, gx])
        exp = texenv(GL_REPLACE, GL_RGBA, pred[(gx, gy)], (1, 1, 1, 1))
        stt['pix'] += 1
        # statistics about which levels / fractions occurred (from the model's quad info)
        q = (gx & ~1, gy & ~1)
        if q not in qcache:
            s0, t0 = stq(*q); s1, t1 = stq(q[0] + 1, q[1]); s2, t2 = stq(q[0], q[1] + 1)
            qcache[q] = smp.quad_lod((F(s1 - s0), F(t1 - t0), F(s2 - s0), F(t2 - t0)))
        pos, l0, l1, fp = qcache[q]
        stt['levels'][l0] = stt['levels'].get(l0, 0) + 1
        stt['frac'] += fp > 0
        stt['mag'] += not pos
        if exp != got:
            stt['bad'] += 1
            if stt['shown'] < 3:
                stt['shown'] += 1
                print("  mismatch", key, (tw, th), params, (gx, gy), "exp", exp, "got", got, "quad", qcache[q])


CONFIGS = [(mn, mg, wr) for wr in (GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP)
           for mn in (GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR)
           for mg in (GL_NEAREST, GL_LINEAR)]
SIZES = [(32, 32), (64, 16), (16, 8), (8, 64), (24, 10), (13, 7), (20, 33), (5, 12), (64, 64), (1, 16)]


def random_params(rng):
    p = {}
    r = rng.integers(0, 6)
    if r == 0: p['bias'] = float(rng.choice([-1.5, -0.3, 0.25, 0.7, 1.0, 2.3, rng.uniform(-3, 3)]))
    if r == 1: p['ubias'] = float(rng.uniform(-2, 2)); p['bias'] = float(rng.uniform(-1, 1))
    if r == 2: p['minlod'] = float(rng.uniform(-1, 3))
    if r == 3: p['maxlod'] = float(rng.uniform(-0.5, 4))
    if r == 4:
        p['minlod'] = float(rng.uniform(0, 2)); p['maxlod'] = float(rng.uniform(0, 4))
        if rng.integers(0, 3) == 0: p['maxlod'] = p['minlod']
    if r == 5:
        p['base'] = int(rng.integers(0, 3)); p['maxlevel'] = int(rng.integers(p['base'], 6))
        if rng.integers(0, 2): p['bias'] = float(rng.uniform(-1, 2))
    return p


if __name__ == "__main__":
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    M.VARIANT = sys.argv[2] if len(sys.argv) > 2 and sys.argv[2] != '-' else None
    mode = sys.argv[3] if len(sys.argv) > 3 else 'basic'
    rng = np.random.default_rng(seed)
    ntri = int(os.environ.get("NTRI", "2"))
    stats = {}
    for (mn, mg, wr) in CONFIGS:
        for rep in range(ntri):
            tw, th = SIZES[int(rng.integers(0, len(SIZES)))]
            params = random_params(rng) if mode == 'params' else {}
            key = (NAME[mn], NAME[mg], NAME[wr]) + ((mode,) if mode != 'basic' else ())
            one(rng, mn, mg, wr, tw, th, stats, params=params, key=key)
    tot = totp = 0
    for k, v in stats.items():
        lv = " ".join(f"L{l}:{n}" for l, n in sorted(v['levels'].items()))
        print(f"{' '.join(k):28s} pixels {v['pix']:5d} mismatches {v['bad']:4d}  mag {v['mag']:4d} frac>0 {v['frac']:4d}  {lv}")
        tot += v['bad']; totp += v['pix']
    print(f"TOTAL pixels {totp} mismatches {tot} (variant {M.VARIANT}, mode {mode}, seed {seed})")

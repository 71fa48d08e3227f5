#!/usr/bin/python3
"""Per-pixel constant-attribute quads: each pixel gets an exactly known (s,t)
and colour, so the sampler + texenv + output conversion are tested in
isolation.  Compares llvmpipe (via ./texprobe) with model.py."""
import subprocess, sys, os, itertools
import numpy as np
from model import *

HERE = os.path.dirname(os.path.abspath(__file__))
W = H = 64
rng = np.random.default_rng(int(os.environ.get("SEED", sys.argv[1] if len(sys.argv) > 1 and sys.argv[1].isdigit() else 1)))
NCOMP = {GL_RGBA: 4, GL_RGB: 3, GL_LUMINANCE: 1, GL_ALPHA: 1, GL_INTENSITY: 1, GL_LUMINANCE_ALPHA: 2}


def coords(n, size):
    """float32 coords: random + values near texel edges/centres and lerp ties."""
    out = []
    for _ in range(n):
        r = rng.integers(0, 5)
        if r == 0:
            v = F(rng.uniform(-2.5, 3.5))
        elif r == 1:  # near texel boundaries k/size
            k = rng.integers(-2 * size, 3 * size + 1)
            v = F(k / size)
            for _ in range(rng.integers(-3, 4) if True else 0):
                pass
            d = int(rng.integers(-3, 4))
            for _ in range(abs(d)):
                v = np.nextafter(v, F(np.inf) if d > 0 else F(-np.inf))
        elif r == 2:  # near texel centres (k+0.5)/size
            k = rng.integers(-2 * size, 3 * size)
            v = F((k + 0.5) / size)
            d = int(rng.integers(-3, 4))
            for _ in range(abs(d)):
                v = np.nextafter(v, F(np.inf) if d > 0 else F(-np.inf))
        elif r == 3:  # exact 1/512-of-texel steps, incl. half-way ties of s*size*256
            k = rng.integers(-2 * size * 512, 3 * size * 512)
            v = F(k / (size * 512.0))
        else:
            v = F(rng.uniform(0, 1))
        out.append(F(v))
    return out


def run(ifmt, filt, wrap, env, colour_mode, tw, th, border=(0, 0, 0, 0)):
    base = ifmt
    nc = NCOMP[base]
    data = rng.integers(0, 256, size=(th, tw, nc))
    tex = [[tuple(int(x) for x in data[j][i]) for i in range(tw)] for j in range(th)]
    S = coords(W * H, tw); T = coords(W * H, th)
    cols = []
    for k in range(W * H):
        if colour_mode == 'white':
            cols.append((1.0, 1.0, 1.0, 1.0))
        else:
            cols.append(tuple(float(F(x)) for x in rng.uniform(0, 1, 4)))
    lines = [f"fb {W} {H}", f"tex {tw} {th} {ifmt} {GL_LUMINANCE if base == GL_INTENSITY else base}",
             " ".join(str(int(x)) for x in data.reshape(-1)),
             f"filter {filt} {filt}", f"wrap {wrap} {wrap}", f"env {env}",
             "border " + " ".join(repr(float(x)) for x in border), "ortho",
             f"pquads {W*H}"]
    for k in range(W * H):
        x, y = k % W, k // W
        lines.append(f"{x} {y} {float(S[k]).hex()} {float(T[k]).hex()} " +
                     " ".join(float(c).hex() for c in cols[k]))
    lines.append("end")
    scene = os.path.join(HERE, f"scene_pq_{os.getpid()}.txt"); outf = os.path.join(HERE, f"out_pq_{os.getpid()}.rgba")
    open(scene, "w").write("\n".join(lines) + "\n")
    subprocess.run([os.path.join(HERE, "texprobe"), scene, outf], check=True)
    img = np.fromfile(outf, dtype=np.uint8).reshape(H, W, 4)
    bad = 0; first = None
    for k in range(W * H):
        x, y = k % W, k // W
        tc = sample(tex, base, S[k], T[k], filt, wrap, wrap, border)
        exp = texenv(env, base, tc, cols[k])
        got = tuple(int(v) for v in img[y, x])
        if exp != got:
            bad += 1
            if first is None:
                first = (x, y, float(S[k]), float(T[k]), exp, got)
    name = {GL_NEAREST: 'NEAREST', GL_LINEAR: 'LINEAR'}[filt]
    wn = {GL_REPEAT: 'REPEAT', GL_CLAMP_TO_EDGE: 'CLAMP_TO_EDGE', GL_CLAMP: 'CLAMP'}[wrap]
    en = {GL_REPLACE: 'REPLACE', GL_MODULATE: 'MODULATE', GL_DECAL: 'DECAL'}[env]
    fn = {GL_RGBA: 'RGBA', GL_RGB: 'RGB', GL_LUMINANCE: 'L', GL_ALPHA: 'A',
          GL_INTENSITY: 'I', GL_LUMINANCE_ALPHA: 'LA'}[ifmt]
    print(f"{fn:4s} {tw}x{th} {name:7s} {wn:13s} {en:8s} {colour_mode:6s}: "
          f"{W*H-bad}/{W*H} exact" + (f"  first mismatch {first}" if first else ""))
    return bad


if __name__ == "__main__":
    total = 0
    sizes = [(4, 4), (5, 3), (1, 1), (16, 8), (3, 7)]
    for (tw, th) in sizes:
        for filt in (GL_NEAREST, GL_LINEAR):
            for wrap in (GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP):
                total += run(GL_RGBA, filt, wrap, GL_REPLACE, 'white', tw, th)
    for filt in (GL_NEAREST, GL_LINEAR):
        for wrap in (GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP):
            for env in (GL_MODULATE, GL_DECAL):
                total += run(GL_RGBA, filt, wrap, env, 'random', 4, 4)
            total += run(GL_RGBA, filt, wrap, GL_LINEAR and GL_REPLACE, 'random', 5, 3,
                         border=(0.25, 0.5, 0.75, 1.0))
    for ifmt in (GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY, GL_LUMINANCE_ALPHA):
        for filt in (GL_NEAREST, GL_LINEAR):
            for env in (GL_REPLACE, GL_MODULATE, GL_DECAL):
                total += run(ifmt, filt, GL_REPEAT, env, 'random', 4, 4)
            total += run(ifmt, filt, GL_CLAMP, GL_MODULATE, 'random', 3, 5)
    print("TOTAL mismatching pixels:", total)

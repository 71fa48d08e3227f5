#!/usr/bin/python3
"""GL_BLEND / GL_ADD: per-pixel quads with known (s,t), colour; 64 env colours per scene.
usage: run_env.py [seed] [variant]"""
import subprocess, sys, os
import numpy as np
from model import *
from envmodel import *

HERE = os.path.dirname(os.path.abspath(__file__))
W = H = 64
seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
variant = sys.argv[2] if len(sys.argv) > 2 else None
rng = np.random.default_rng(seed)
NCOMP = {GL_RGBA: 4, GL_RGB: 3, GL_LUMINANCE: 1, GL_ALPHA: 1, GL_INTENSITY: 1, GL_LUMINANCE_ALPHA: 2}
FN = {GL_RGBA: 'RGBA', GL_RGB: 'RGB', GL_LUMINANCE: 'L', GL_ALPHA: 'A', GL_INTENSITY: 'I', GL_LUMINANCE_ALPHA: 'LA'}

def rcol(out_of_range=False):
    r = rng.integers(0, 4)
    if out_of_range:
        return [float(F(x)) for x in rng.uniform(-1.0, 2.0, 4)]
    if r == 0:
        return [float(F(int(x) / 255.0)) for x in rng.integers(0, 256, 4)]
    if r == 1:
        return [float(F(x)) for x in rng.choice([0.0, 1.0, 0.5, 0.25, 0.75], 4)]
    return [float(F(x)) for x in rng.uniform(0, 1, 4)]

def run(ifmt, filt, wrap, env, tw=5, th=3, oor=False):
    nc = NCOMP[ifmt]
    data = rng.integers(0, 256, size=(th, tw, nc))
    if rng.integers(0, 2):
        data[rng.uniform(size=data.shape) < 0.2] = 255
        data[rng.uniform(size=data.shape) < 0.2] = 0
    tex = [[tuple(int(x) for x in data[j][i]) for i in range(tw)] for j in range(th)]
    S = [F(x) for x in rng.uniform(-0.5, 1.5, W * H)]
    T = [F(x) for x in rng.uniform(-0.5, 1.5, W * H)]
    cols = [rcol() for _ in range(W * H)]
    envs = [rcol(oor) for _ in range(H)]
    lines = [f"fb {W} {H}", f"tex {tw} {th} {ifmt} {GL_LUMINANCE if ifmt == GL_INTENSITY else ifmt}",
             " ".join(str(int(x)) for x in data.reshape(-1)),
             f"filter {filt} {filt}", f"wrap {wrap} {wrap}", f"env {env}",
             "border 0.3 0.6 0.1 0.8", "ortho"]
    for y in range(H):
        lines.append("envcolor " + " ".join(float(c).hex() for c in envs[y]))
        lines.append(f"pquads {W}")
        for x in range(W):
            k = y * W + x
            lines.append(f"{x} {y} {float(S[k]).hex()} {float(T[k]).hex()} " + " ".join(float(c).hex() for c in cols[k]))
    lines.append("end")
    sc = os.path.join(HERE, f"sc_env_{os.getpid()}.txt"); of = os.path.join(HERE, f"o_env_{os.getpid()}.rgba")
    open(sc, "w").write("\n".join(lines) + "\n")
    subprocess.run([os.path.join(HERE, "texprobe"), sc, of], check=True)
    img = np.fromfile(of, dtype=np.uint8).reshape(H, W, 4)
    bad = 0; first = None
    for k in range(W * H):
        x, y = k % W, k // W
        tc = sample(tex, ifmt, S[k], T[k], filt, wrap, wrap, border_for(ifmt, (0.3, 0.6, 0.1, 0.8)))
        envc = envs[y] if variant == "noenvclamp" else [min(max(c, 0.0), 1.0) for c in envs[y]]     # glTexEnv clamps ENV_COLOR
        exp = to_u8(texenv_ba(env, ifmt, tc, cols[k], envc, variant))
        got = tuple(int(v) for v in img[y, x])
        if exp != got:
            bad += 1
            if first is None: first = (x, y, exp, got, [float(v) for v in tc], cols[k], envs[y])
    print(f"{FN[ifmt]:4s} {'NEAREST' if filt == GL_NEAREST else 'LINEAR':7s} "
          f"{ {GL_REPEAT:'REPEAT',GL_CLAMP:'CLAMP',GL_CLAMP_TO_EDGE:'EDGE'}[wrap]:6s} "
          f"{'BLEND' if env == GL_BLEND else 'ADD':5s} envcol{'[-1,2]' if oor else '[0,1]'}: {W*H-bad}/{W*H}"
          + (f" first {first}" if first else ""))
    return bad

tot = 0; n = 0
for ifmt in (GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY, GL_LUMINANCE_ALPHA):
    for env in (GL_BLEND, GL_ADD):
        for filt, wrap in ((GL_NEAREST, GL_REPEAT), (GL_LINEAR, GL_REPEAT), (GL_LINEAR, GL_CLAMP)):
            tot += run(ifmt, filt, wrap, env); n += 1
        tot += run(ifmt, GL_LINEAR, GL_CLAMP, env, oor=True); n += 1
print(f"configs {n}, pixels {n*W*H}, TOTAL mismatching pixels: {tot}")

#!/usr/bin/python3
"""Large |s|,|t| (up to ~3000) and large / NPOT textures: checks REPEAT
precision rules (POT: integer AND after s*size; NPOT: fract(s) first)."""
import numpy as np, run_pquads
from model import *
rng = run_pquads.rng
def coords(n, size):
    out = []
    for _ in range(n):
        e = rng.uniform(0, 11.5)
        v = F(rng.choice([-1, 1]) * 2.0 ** e * rng.uniform(1, 2))
        out.append(v)
    return out
run_pquads.coords = coords
tot = 0
for (tw, th) in [(256, 2), (3, 300), (1000, 1), (64, 64), (7, 5)]:
    for filt in (GL_NEAREST, GL_LINEAR):
        for wrap in (GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP):
            tot += run_pquads.run(GL_RGBA, filt, wrap, GL_REPLACE, 'white', tw, th)
print("TOTAL mismatching pixels:", tot)

#!/usr/bin/python3
"""Mixed wrap modes: any GL_CLAMP on S or T forces the SoA float sampler
for both axes (REPEAT/CLAMP_TO_EDGE then use the float formulas)."""
import numpy as np, run_pquads
from model import *
orig = run_pquads.run
tot = 0
def run2(ifmt, filt, ws, wt, env, cm, tw, th, border=(0, 0, 0, 0)):
    # patch the wrap line: run() writes 'wrap W W'; emulate by temporarily wrapping sample()
    import model
    real_sample = model.sample
    run_pquads.sample = lambda tex, fb, s, t, f, a, b, bo=(0,0,0,0): real_sample(tex, fb, s, t, f, ws, wt, bo)
    real_open = open
    def patched_open(path, mode='r', *a, **k):
        fh = real_open(path, mode, *a, **k)
        if 'w' in mode and 'scene_pq' in str(path):
            class Wr:
                def write(self, s):
                    return fh.write(s.replace(f"wrap {ws} {ws}", f"wrap {ws} {wt}"))
                def __enter__(self): return self
                def __exit__(self, *e): fh.close()
            return Wr()
        return fh
    run_pquads.open = patched_open
    try:
        return orig(ifmt, filt, ws, env, cm, tw, th, border)
    finally:
        run_pquads.sample = real_sample; del run_pquads.open
for (tw, th) in [(4, 4), (5, 3), (16, 7)]:
    for filt in (GL_NEAREST, GL_LINEAR):
        for ws, wt in [(GL_REPEAT, GL_CLAMP), (GL_CLAMP, GL_REPEAT), (GL_CLAMP_TO_EDGE, GL_CLAMP), (GL_CLAMP, GL_CLAMP_TO_EDGE)]:
            print(f"S={ws:#x} T={wt:#x}", end=" ")
            tot += run2(GL_RGBA, filt, ws, wt, GL_REPLACE, 'white', tw, th, border=(0.2, 0.4, 0.6, 0.8))
print("TOTAL mismatching pixels:", tot)

#!/usr/bin/python3
"""Sensitivity of the SoA (GL_CLAMP) float path: lerp without FMA, and
8-bit AoS-style lerp instead of float lerp."""
import sys, numpy as np, model, run_pquads
from model import *
v = sys.argv[1]
if v == 'nofma':
    model.fma32 = lambda a, b, c: F(F(F(a) * F(b)) + F(c))
elif v == 'aos_for_clamp':   # pretend GL_CLAMP were handled like CLAMP_TO_EDGE in AoS
    real = model.sample
    def s(tex, fb, s_, t, f, ws, wt, bo=(0, 0, 0, 0)):
        m = lambda w: GL_CLAMP_TO_EDGE if w == GL_CLAMP else w
        return model.sample_aos(tex, fb, daz(s_), daz(t), f, m(ws), m(wt))
    run_pquads.sample = s
for (tw, th) in [(4, 4), (5, 3)]:
    run_pquads.run(GL_RGBA, GL_LINEAR, GL_CLAMP, GL_REPLACE, 'white', tw, th, border=(0.2, 0.4, 0.6, 0.8))
